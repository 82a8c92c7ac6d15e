ground:
  enabled: true
  height_m: -0.5
  restitution: 0.3
limits: {max_touchdown_speed_m_s: 1.5}
vehicle:
  rotors:
    arms:
      - {angle_deg: 90, spin: cw}
      - {angle_deg: -90, spin: cw, length_m: 0.2}
      - {angle_rad: 3.14159, spin: ccw}
      - {angle_deg: 0, spin: ccw, thrust_axis: [0.1, 0, 1]}
