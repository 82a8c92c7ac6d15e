name: faults-list
duration_s: 2
vehicles:
  - mass_kg: 0.6
    faults: [{rotor: 1, at_s: 0.2}]
    initial: {position_m: [0, 0, 5]}
    controller: {name: pid-cascade}
