# The 6PUS-UPU robot of MODEL.md (sections 1 and 5): copy and edit. SI units, angles in degrees.
# Every number is an assumption of the engineering model ([A] there): the paper gives none.
geometry:
  base_radius: 0.600                                   # R_b, radius of the column axes
  column_azimuths_deg: [80, 100, 200, 220, 320, 340]   # phi_i, columns i = 1..6
  platform_radius: 0.300                               # r_p, radius of the S-joint circle
  joint_azimuths_deg: [40, 140, 160, 260, 280, 20]     # psi_i, S joints i = 1..6 (in {B})
  link_length: 0.650                                   # L, slider U joint to platform S joint
  home_height: 0.928                                   # O_B above O_A at home (the paper's 928 mm)
masses:
  platform: 80.0                                       # m_p, COM at O_B
  platform_inertia: [2.0, 2.0, 3.6]                    # diag(I_p) about O_B in {B}
  slider: 8.0                                          # m_s, carriage + nut + U joint
  link: 3.0                                            # m_l, lumped half to the slider, half to O_B
  gravity: 9.81                                        # |g|, acting along -z
servo:                                                 # PMSM + inverter + ball screw per axis (paper Table 2)
  inductance: 0.00027                                  # L (H), L_d = L_q
  resistance: 1.3                                      # R (ohm)
  pole_pairs: 1                                        # P_n
  rotor_inertia: 0.0062                                # J_m (kg m^2), rotor + screw
  torque_constant: 0.167                               # K_t (N m/A), also the back-EMF constant (V s/rad)
  inverter_time_constant: 0.0001                       # tau_v (s)
  inverter_gain: 4.43                                  # K_n
  screw_ratio: 0.0015915494309189533                   # K_s = 5/pi mm/rad (m/rad): lead 10 mm
  voltage_limit: 300.0                                 # |u_q| (V)
  current_limit: 25.0                                  # |i_ref| (A)
  current_model: reduced                               # `reduced` (first-order lag 2 tau_v) or `full` (dq loop at 10 kHz)
plant:                                                 # what the controllers do not know
  viscous_friction: 0.001                              # b_m (N m s/rad), mismatch set of MODEL.md 8.3
  coulomb_friction: 20.0                               # F_c per slider (N)
nominal_model:                                         # the controllers' model, as fractions of the plant's
  platform_mass_factor: 0.9                            # m_p -10 %
  rotor_inertia_factor: 0.9                            # J_m -10 %
control:
  position_gain: 15.0                                  # K_pp (1/s), paper Table 3 K_p
  velocity_feedforward: 1.0                            # k_ff
  speed_bandwidth: 300.0                               # omega_c (rad/s): K_pv = J_m omega_c / K_t, K_iv = K_pv omega_c / 4
  position_law: p_pi                                   # `p_pi` (P/PI/PI cascade) or `paper_pid` (position_pid, no feedforward)
  position_pid: { kp: 15.0, ki: 50.0, kd: 1.5 }        # paper Table 3, on the slider error (m -> m/s of the screw)
  force_pi: { kp: 0.65, ki: 5.7 }                      # paper Table 3, u_F in N
  fuzzy:                                               # the force branch's fuzzy PI (MODEL.md 7.2)
    rule_base: builtin:paper_table1                    # fuzzy-core's copy, or a path relative to this file
    k_e: 0.1                                           # 1/N
    k_ec: 0.011403508771929825                         # s/N = k_e K_FP / K_FI
    k_du: 0.75
    gain_factor: 2.0                                   # G_du = factor * K_FI / (k_du k_e): the PI's small-signal gains times factor ("fuzzy 2x"; pi_matched runs a PI at them)
    ec_filter: 0.005                                   # s (0: no filter)
  fuzzy_positional:                                    # eq. 25 corrected: u_F = k_fp F + k_fi int(F dt), same rule base and EC filter (MODEL.md 7.2)
    k_e: 0.1                                           # 1/N
    k_ec: 0.0005                                       # s/N: K_P = k_fp k_e + k_fi k_ec = 1.243 + 0.057 = 1.30
    k_fp: 12.43                                        # N
    k_fi: 114.0                                        # N/s: K_I = k_fi k_e = 11.4 (the incremental law's 2x); K_D = k_fp k_ec = 0.0062 s (9.3 dB gain margin)
  sample_time: 0.0005                                  # controllers and min-norm reference (s): 2 kHz
trajectory:                                            # MODEL.md 8.1 (mm); z fixed at home_height
  waypoints_mm: [[0, 0], [-100, -11], [0, 0], [100, 100]]
  segment_time: 2.0
  dwell_time: 0.5
  initial_hold: 0.5
  final_hold: 1.0
interference:                                          # MODEL.md 8.2
  process_sigma: 20.0                                  # N, on slider 6, white noise through a first-order filter
  process_bandwidth: 20.0                              # Hz
  sensor_sigma: 5.0                                    # N, on the branch-6 force sensor
simulation:
  step: 0.0005                                         # RK4 step (s)
  metrics_after: 0.6                                   # figures of merit from this time on (s)
