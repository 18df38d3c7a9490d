# The 6PUS-UPU robot of robot-model.md (sections 1 and 5): copy and edit. SI units, angles in degrees.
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
