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
  learned_walks_x:       # what the thesis reports: one walk in one figure, no number for straightness, tilt or speed
    text: "the hexapod learned to walk: the greedy learned policy walks in +x, farther than random feasible policies, mainly in +x (|drift| < distance), without a fall"
    source: "003_0efb416e21d204ad.txt, section 5.6.3 ('learned to walk well ... walking in the right direction using the optimal policy') and Fig. 5.17 ('moving on the desired direction (+x)')"
  lambda_faster:
    text: "the Lambda FIS evaluates in less than half the time of the 6-input FIS"
    source: "003_0efb416e21d204ad.txt, section 5.3, Table 5.2"
# Our own claims and criteria, NOT the thesis's findings: each says so in its text (and so in the README).
ours:
  straight_little_tilt:  # section 5.1 states this as the goal the actions are learned for, not as a result
    text: "Ours, from the thesis's goal (sec. 5.1), not a reported result: the greedy learned policy walks straight with little tilt (per metre: path within 0.25 m drift per m, heading change <= 0.1 rad per m; peak tilt <= 0.15 rad; >= 3 mm per move; no fall)"
    source: "project criterion derived from 003_0efb416e21d204ad.txt, section 5.1 ('walking on a straight line while minimizing tilt and other undesired translations'); thresholds ours"
  fault_tolerant:        # sections 5.5 and 5.7 assert it; the thesis shows no fault experiment
    text: "Ours (the thesis asserts fault tolerance in secs. 5.5 and 5.7 but shows no experiment): with leg 2 limp, the greedy learned policy still walks in +x, farther than random feasible policies, mainly in +x, without a fall"
    source: "our experiment (gait_learning_fault.yaml); the assertion: 003_0efb416e21d204ad.txt, sections 5.5 ('Even if a failure has been caused in one or two legs, it can learn how to walk') and 5.7"
