speed_kmh: 30
---
speed_kmh: 40
