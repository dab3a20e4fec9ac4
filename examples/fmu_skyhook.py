"""A skyhook controller written in Python, closing the loop around halfcar's FMU through FMPy.

Each body corner gets an actuator in parallel with its suspension (the FMU's inputs
``rear_force_n`` and ``front_force_n``, positive pushing the corner and its wheel apart). The
ideal active skyhook (Karnopp, Crosby & Harwood 1974) pushes against the corner's absolute
vertical velocity, as a damper hung from the sky would:

    F = -c_sky * v_corner,   v_corner = v_body ± arm * pitch_rate * cos(theta)

(``+`` with the rear arm l_CG, ``-`` with the front arm l - l_CG, the heights of spec §1). The
actuator's power is F times its own extension rate, ``v_corner - v_wheel``; its mean absolute
value is what the battery pays.

    halfcar fmu --config configs/fmu.yaml --out halfcar.fmu
    python examples/fmu_skyhook.py halfcar.fmu 4000
"""

from __future__ import annotations

import math
import sys
from typing import Dict, Optional

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave


def ride(fmu_path: str, c_sky: float, stop_time: Optional[float] = None) -> Dict[str, float]:
    """Rides the co-simulation FMU at ``fmu_path`` with a skyhook of ``c_sky`` N·s/m at each
    corner (0: the passive car) to ``stop_time`` (default: the FMU's default experiment), one
    communication step per solver step; returns the seat's acceleration RMS, the body's
    velocity RMS and the actuators' mean absolute power."""
    description = read_model_description(fmu_path)
    reference = {v.name: v.valueReference for v in description.modelVariables}
    start = {v.name: v.start for v in description.modelVariables}
    experiment = description.defaultExperiment
    step = float(experiment.stepSize)
    stop = float(stop_time if stop_time is not None else experiment.stopTime)

    # The body's lever arms (spec §2): its centre of gravity lumps chassis and battery.
    chassis, battery = float(start["vehicle.chassis.mass_kg"]), float(start["vehicle.battery.mass_kg"])
    cg = (
        chassis * float(start["vehicle.chassis.cg_m"])
        + battery * float(start["vehicle.battery.position_m"])
    ) / (chassis + battery)
    arm_rear, arm_front = cg, float(start["vehicle.wheelbase_m"]) - cg

    folder = extract(fmu_path)
    fmu = FMU2Slave(
        guid=description.guid,
        unzipDirectory=folder,
        modelIdentifier=description.coSimulation.modelIdentifier,
        instanceName="skyhook",
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()

    read = [reference[n] for n in (
        "v_body_m_s", "pitch_rate_rad_s", "theta_rad",
        "v_rear_unsprung_m_s", "v_front_unsprung_m_s", "a_seat_m_s2",
    )]
    forces = [reference["rear_force_n"], reference["front_force_n"]]
    seat_square = body_square = power = 0.0
    samples = 0
    steps = int(round(stop / step))
    for k in range(steps):
        v_body, pitch_rate, theta, v_rear_wheel, v_front_wheel, a_seat = fmu.getReal(read)
        turn = pitch_rate * math.cos(theta)
        v_rear, v_front = v_body + arm_rear * turn, v_body - arm_front * turn
        rear, front = -c_sky * v_rear, -c_sky * v_front
        fmu.setReal(forces, [rear, front])
        seat_square += a_seat * a_seat
        body_square += v_body * v_body
        power += abs(rear * (v_rear - v_rear_wheel)) + abs(front * (v_front - v_front_wheel))
        samples += 1
        fmu.doStep(currentCommunicationPoint=k * step, communicationStepSize=step)
    fmu.terminate()
    fmu.freeInstance()
    return {
        "seat_acc_rms_m_s2": math.sqrt(seat_square / samples),
        "body_velocity_rms_m_s": math.sqrt(body_square / samples),
        "actuator_power_mean_w": power / samples,
    }


def main() -> None:
    path = sys.argv[1] if len(sys.argv) > 1 else "halfcar.fmu"
    c_sky = float(sys.argv[2]) if len(sys.argv) > 2 else 4000.0
    passive = ride(path, 0.0)
    skyhook = ride(path, c_sky)
    print(f"{'':28}{'passive':>12}{'skyhook':>12}")
    for key in passive:
        print(f"{key:28}{passive[key]:12.4f}{skyhook[key]:12.4f}")


if __name__ == "__main__":
    main()
