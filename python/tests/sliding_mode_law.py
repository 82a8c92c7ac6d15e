"""An independent Python re-implementation of the sliding-mode law of Salazar et al. 2024 with
alpha feedback into the trajectory (MODEL.md; the C++ law is controllers/SlidingModeController),
written from the equations with plain floats and the math module. Used to prove that a Python
controller goes through the same fixed-rate callback as the C++ one: same inputs, same
zero-order hold, same telemetry to 1e-9."""

import math


class SlidingModeLaw:
    def __init__(self, plant, k_z_N=0.44, lambda_z_1_s=2.0, k_x_m_s2=0.89, lambda_x_1_s=1.0,
                 k_tau_Nm=1.53, lambda_theta_1_s=20.0, k_alpha_m_s_rad=1.0, k_y_m_s2=0.89,
                 lambda_y_1_s=1.0, k_tau_roll_Nm=1.53, lambda_phi_1_s=20.0, k_beta_m_s_rad=1.0,
                 kp_yaw_Nm_rad=0.2, kd_yaw_Nm_s_rad=0.05, max_tilt_rad=math.pi / 4):
        self.m_tot = plant.total_mass_kg
        self.g = plant.gravity_m_s2
        self.dt = plant.control_period_s
        self.thrust_max = 4.0 * plant.max_rotor_thrust_N
        self.k = dict(k_z=k_z_N, lz=lambda_z_1_s, kx=k_x_m_s2, lx=lambda_x_1_s, kt=k_tau_Nm,
                      lt=lambda_theta_1_s, ka=k_alpha_m_s_rad, ky=k_y_m_s2, ly=lambda_y_1_s,
                      ktr=k_tau_roll_Nm, lp=lambda_phi_1_s, kb=k_beta_m_s_rad, kpy=kp_yaw_Nm_rad,
                      kdy=kd_yaw_Nm_s_rad, tilt=max_tilt_rad)
        self.reset()

    def reset(self):
        self.int_alpha = 0.0
        self.int_beta = 0.0

    @staticmethod
    def _clamp(v, lo, hi):
        return min(max(v, lo), hi)

    def update(self, o, ref):
        k = self.k
        R = o.R_WB
        pitch = math.asin(self._clamp(-R[2, 0], -1.0, 1.0))
        roll = math.atan2(R[2, 1], R[2, 2])
        yaw = math.atan2(R[1, 0], R[0, 0])
        p, q, r = (float(x) for x in o.w_B_rad_s)
        sphi, cphi = math.sin(roll), math.cos(roll)
        roll_rate = p + (q * sphi + r * cphi) * math.tan(pitch)
        pitch_rate = q * cphi - r * sphi
        yaw_rate = (q * sphi + r * cphi) / math.cos(pitch)

        # alpha / beta fed back into the desired trajectory
        self.int_alpha += o.alpha_rad * self.dt
        self.int_beta += o.beta_rad * self.dt
        pr, vr, ar = ref.p_W_m, ref.v_W_m_s, ref.a_W_m_s2
        xd = pr[0] + k["ka"] * self.int_alpha
        vxd = vr[0] + k["ka"] * o.alpha_rad
        axd = ar[0] + k["ka"] * o.alpha_rate_rad_s
        yd = pr[1] + k["kb"] * self.int_beta
        vyd = vr[1] + k["kb"] * o.beta_rad
        ayd = ar[1] + k["kb"] * o.beta_rate_rad_s

        pos, vel = o.p_W_m, o.v_W_m_s
        ex, exd = pos[0] - xd, vel[0] - vxd
        ey, eyd = pos[1] - yd, vel[1] - vyd
        theta1 = -k["kx"] * math.atan(exd + k["lx"] * ex) + axd - exd
        phi1 = -k["ky"] * math.atan(eyd + k["ly"] * ey) + ayd - eyd
        c, s = math.cos(yaw), math.sin(yaw)
        forward, left = c * theta1 + s * phi1, -s * theta1 + c * phi1
        theta_d = self._clamp(math.atan(forward / self.g), -k["tilt"], k["tilt"])
        phi_d = self._clamp(-math.atan(left * math.cos(theta_d) / self.g), -k["tilt"], k["tilt"])

        tau_pitch = -k["kt"] * math.atan(pitch_rate + k["lt"] * (pitch - theta_d))
        tau_roll = -k["ktr"] * math.atan(roll_rate + k["lp"] * (roll - phi_d))
        yaw_err = math.remainder(yaw - ref.yaw_rad, 2.0 * math.pi)
        tau_yaw = -k["kpy"] * yaw_err - k["kdy"] * yaw_rate

        ez, ezd = pos[2] - pr[2], vel[2] - vr[2]
        r1 = -1.0 * ezd - k["k_z"] * math.atan(ezd + k["lz"] * ez)
        tilt_cos = max(math.cos(pitch) * math.cos(roll), math.cos(k["tilt"]))
        thrust = self._clamp((self.m_tot * (self.g + ar[2]) + r1) / tilt_cos, 0.0,
                             self.thrust_max)
        return thrust, (tau_roll, tau_pitch, tau_yaw)
