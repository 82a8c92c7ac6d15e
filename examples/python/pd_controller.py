"""A custom cascaded PD controller in Python, flying the paper's abrupt stop (Fig. 4) through the
same fixed-rate callback as the C++ laws, with and without feeding the slung angle alpha back
into the velocity reference (the paper's idea, in its simplest form).

    PYTHONPATH=build/python python3 examples/python/pd_controller.py
"""

import math

import slungsim


class CascadedPD:
    """Position PD -> desired acceleration -> desired tilt -> attitude PD torque, in plain floats
    (NumPy's per-call overhead on 3-vectors would cost more than the physics).

    k_alpha_m_s_rad > 0 feeds the slung angle into the desired trajectory as the paper does:
    x_d += k int(alpha) dt, v_d += k alpha, a_d += k alpha_dot (and beta on y)."""

    def __init__(self, plant, k_alpha_m_s_rad=0.0, kp_1_s2=0.5, kd_1_s=1.0, kp_z_1_s2=4.0,
                 kd_z_1_s=3.0, attitude_bandwidth_rad_s=12.0, max_tilt_rad=0.6):
        self.m = plant.total_mass_kg
        self.g = plant.gravity_m_s2
        self.dt = plant.control_period_s
        self.inertia = [float(i) for i in plant.inertia_B_kgm2]
        self.k_alpha = k_alpha_m_s_rad
        self.kp, self.kd, self.kp_z, self.kd_z = kp_1_s2, kd_1_s, kp_z_1_s2, kd_z_1_s
        self.kp_att = attitude_bandwidth_rad_s ** 2  # critically damped attitude loop
        self.kd_att = 2.0 * attitude_bandwidth_rad_s
        self.max_tilt = max_tilt_rad
        self.max_thrust_N = plant.max_thrust_N
        self.reset()

    def reset(self):
        self.int_alpha = self.int_beta = 0.0

    def update(self, o, ref):
        px, py, pz = o.p_W_m.tolist()
        vx, vy, vz = o.v_W_m_s.tolist()
        rx, ry, rz = ref.p_W_m.tolist()
        rvx, rvy, rvz = ref.v_W_m_s.tolist()
        rax, ray, raz = ref.a_W_m_s2.tolist()
        k = self.k_alpha
        self.int_alpha += o.alpha_rad * self.dt
        self.int_beta += o.beta_rad * self.dt
        rx, rvx, rax = rx + k * self.int_alpha, rvx + k * o.alpha_rad, rax + k * o.alpha_rate_rad_s
        ry, rvy, ray = ry + k * self.int_beta, rvy + k * o.beta_rad, ray + k * o.beta_rate_rad_s
        ax = rax + self.kp * (rx - px) + self.kd * (rvx - vx)
        ay = ray + self.kp * (ry - py) + self.kd * (rvy - vy)
        az = raz + self.kp_z * (rz - pz) + self.kd_z * (rvz - vz)
        w, x, y, z = o.q_WB_wxyz.tolist()
        roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
        pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
        yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
        c, s = math.cos(yaw), math.sin(yaw)
        forward, left = c * ax + s * ay, -s * ax + c * ay
        pitch_d = max(-self.max_tilt, min(self.max_tilt, math.atan2(forward, self.g)))
        roll_d = max(-self.max_tilt,
                     min(self.max_tilt, -math.atan2(left * math.cos(pitch_d), self.g)))
        p, q, r = o.w_B_rad_s.tolist()
        ixx, iyy, izz = self.inertia
        torque = (ixx * (self.kp_att * (roll_d - roll) - self.kd_att * p),
                  iyy * (self.kp_att * (pitch_d - pitch) - self.kd_att * q),
                  izz * (self.kp_att * math.remainder(ref.yaw_rad - yaw, 2 * math.pi)
                         - self.kd_att * r))
        thrust = self.m * (self.g + az) / max(math.cos(roll) * math.cos(pitch), 0.5)
        return min(max(thrust, 0.0), self.max_thrust_N), torque


def main():
    scenario = slungsim.load_scenario("abrupt-stop")
    print(f"{'controller':38s} {'status':10s} {'alpha peak':>11s} {'alpha rms':>10s} "
          f"{'settles':>8s} {'speed':>7s}")
    runs = [("sliding-mode (C++, the paper's)", "sliding-mode"),
            ("PD in Python, no alpha feedback", CascadedPD(scenario.plant, 0.0)),
            ("PD in Python, alpha feedback 1 m/s/rad", CascadedPD(scenario.plant, 1.0))]
    for label, controller in runs:
        sim = slungsim.Simulation(scenario, controller)
        result = sim.run()
        m = result.metrics
        settles = m["alpha_settling_time_s"]
        print(f"{label:38s} {result.status:10s} {m['alpha_peak_rad']:9.3f} rad "
              f"{m['alpha_rms_rad']:8.3f} rad {settles if settles is not None else float('inf'):6.2f} s "
              f"{result.real_time_factor:5.0f}x real time")


if __name__ == "__main__":
    main()
