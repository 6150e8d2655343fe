# Paper values of the SiWaReL hexapod (thesis 003), as data with provenance.
seed: 003_0efb416e21d204ad.txt
table_5_1:
  source: "003_0efb416e21d204ad.txt, §5.2, Table 5.1 'The joint variables of six-legged walking robot in different defined states'"
  note: "The extraction labels leg 6's femur row theta63 twice; the first of the two is theta62 (seeds README)."
  states: [lifted, front, back]   # columns 'state 1', 'state 2', 'state 3' (rad); §5.2: lifted, front and back of rest
  rows:                           # joint: [state 1, state 2, state 3], rad
    theta11: [0.5236, 0.3370, 1.0230]
    theta12: [-1.8928, -0.4593, -0.2759]
    theta13: [2.8055, 1.8850, 2.3446]
    theta21: [1.5708, 1.0595, 2.0821]
    theta22: [-1.8928, -0.4718, -0.4718]
    theta23: [2.8055, 2.1230, 2.1230]
    theta31: [2.6180, 2.1186, 2.8046]
    theta32: [-1.8928, -0.2759, -0.4593]
    theta33: [2.8055, 2.3446, 1.8850]
    theta41: [-2.6180, -2.1186, -2.8046]
    theta42: [-1.8928, -0.2759, -0.4593]
    theta43: [2.8055, 2.3446, 1.8850]
    theta51: [-1.5708, -1.0595, -2.0821]
    theta52: [-1.8928, -0.4718, -0.4718]
    theta53: [2.8055, 2.1230, 2.1230]
    theta61: [-0.5236, -0.3370, -1.0230]
    theta62: [-1.8928, -0.4593, -0.2759]   # printed as a second 'theta63'
    theta63: [2.8055, 1.8850, 2.3446]
speed_eq_1_1:
  source: "003_0efb416e21d204ad.txt, §1.3.2, eq. (1.1) and the sentence after it"
  formula_printed: "V_n = L_s / (T beta) = (L_s / t_T) (1 - beta) / beta,  t_T = (1 - beta) T"
  min_duty_factor: "beta_n = 3 / n"
  note: "With beta = 3/4 the printed formula gives V4 = 1.33 Ls/T; the text's numbers follow V = (Ls/T)(1 - beta)/beta (seeds README)."
  text_values_ls_per_t: {4: 0.33, 6: 1.0, 8: 1.6}
servo:
  source: "003_0efb416e21d204ad.txt, §2.1 (GWS 03T/STD/J)"
  torque_kg_cm: 8.0
  speed_s_per_60deg: 0.27
gaits:
  source: "003_0efb416e21d204ad.txt, §3.3, Fig. 3.7, Figs. 3.8-3.9, Fig. 3.11"
  tripod_duty_factor: 0.5          # §1.3.3: three legs in transfer, beta = 1/2
  wave_order: [4, 5, 6, 3, 2, 1]   # Fig. 3.11 (b)-(m): leg 4, 5, 6, 3, 2, 1 move one at a time
  claims:
    - "Tripod is the fastest statically stable gait (beta = 1/2); wave gait moves one leg at a time and is slower (§1.3.3, §3.3.1)."
    - "In all these gaits static stability is satisfied: the CoM stays inside the support polygon (§1.3.3)."
    - "The robot walks as predicted by the simulations with feed-forward joint arrays (§3.3.2)."
