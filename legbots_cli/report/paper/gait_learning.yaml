# Paper values of thesis 003 chapter 5 (SiWaReL hexapod gait learning), each with its source.
seed_file: 003_0efb416e21d204ad.txt
feasible_pairs:
  value: 45927
  of: 531441            # 729^2
  percent: 8.64
  source: "003_0efb416e21d204ad.txt, section 5.2, text after eq. (5.5) ('only %8.64 (45927 out of 729^2)'), Fig. 5.3"
table_5_2:              # Speed performance comparison of different rewarding systems
  source: "003_0efb416e21d204ad.txt, section 5.3, Table 5.2"
  note: "the Lambda row prints 0.072 s per 1000 evaluations (0.072 ms each) but 0.72 ms per single evaluation; both are kept"
  functional: {s_per_1000: 0.043, ms_single: 0.043}
  fuzzy6: {s_per_1000: 1.834, ms_single: 1.834}
  fuzzy_lambda: {s_per_1000: 0.072, ms_single: 0.72}
sim_time_per_pair_s:
  value: 2.5
  source: "section 5.6 ('Each simulation of every state action takes about 2.5 seconds'), MATLAB Simulink"
claims:
  epsilon_wider:
    text: "bigger epsilon (less greediness) explores a wider state-action space"
    source: "003_0efb416e21d204ad.txt, section 5.6.2, Figs. 5.15-5.16"
  # "random action selection updates Q progressively" (section 5.6.1, Figs. 5.12-5.14) is not a finding: the
  # number of updated pairs can only grow with iterations, so it holds by construction; the figure is kept.
  learned_walks_x:
    text: "the hexapod learned to walk: the optimal policy moves the robot in the desired direction (+x), in a straight line with little tilt"
    source: "003_0efb416e21d204ad.txt, section 5.1 ('walking on a straight line while minimizing tilt and other undesired translations') and section 5.6.3, Fig. 5.17"
  fault_tolerant:
    text: "with a malfunctioning leg the robot can still learn to walk with the healthy legs"
    source: "003_0efb416e21d204ad.txt, sections 5.5 and 5.7"
  lambda_faster:
    text: "the Lambda FIS evaluates in less than half the time of the 6-input FIS"
    source: "003_0efb416e21d204ad.txt, section 5.3, Table 5.2"
