--set vehicle.faults.1.thrust_fraction=0.25
name: faults
duration_s: 2
vehicle:
  faults:
    - {rotor: 2, at_s: 0.5, thrust_fraction: 0.5}
    - {rotor: 2, at_s: 1.0}
    - {rotor: 4, at_s: 1.5, thrust_fraction: 0.9}
