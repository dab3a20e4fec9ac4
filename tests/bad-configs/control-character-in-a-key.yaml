"speed\0kmh": 30
