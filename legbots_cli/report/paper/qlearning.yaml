# Paper values of Wicaksono et al. (2011), "Behaviors Coordination and Learning on Autonomous Navigation of
# Physical Robot", TELKOMNIKA 9(3): the Q-learning experiments (sections 3.1, 4.4-4.7).
seed_file: 001_35fba935060f4212.txt
rewards:
  source: "002_8da5b2c7d04f2746.txt, section 3.1 (001 drops the minus signs)"
  avoid: {none_very_near: 2, one_side_very_near: -1, both_very_near: -2}
  search: {both_very_near: 4, one_side_very_near: -1, none_very_near: -2}
table2:
  source: "001_35fba935060f4212.txt, Table 2, section 4.5"
  note: "One robot per learning rate, one value per cell (no spread given); alpha = 0.25 is absent from the table because that robot did not learn (section 4.5 text)."
  unit: s
  time_s:   # alpha -> before learning (first trial) / after learning (last trial)
    0.5: {before: 15, after: 7}
    0.75: {before: 9, after: 5}
    1.0: {before: 7, after: 7}
  not_learning: [0.25]
fixed_alpha:
  source: "001_35fba935060f4212.txt, section 4.4, Figs. 16-17"
  alpha: 0.7
  gamma: 0.7
  positive_after_steps: 5   # "after 5 steps it starts to collect positive rewards" (text; figure not extracted)
findings:
  avoid_reward_improves:
    claim: "The average reward per 10 iterations gets better over time (negative while learning, positive after a few steps)"
    source: "001_35fba935060f4212.txt, section 4.4, Fig. 16"
  avoid_total_grows:
    claim: "The accumulated reward of obstacle-avoidance learning grows over time"
    source: "001_35fba935060f4212.txt, section 4.4, Fig. 17"
  learns_avoid:
    claim: "The Q-learning robot learns the obstacle task: before learning it bumps into the obstacle sometimes, after learning it passes without bumping"
    source: "001_35fba935060f4212.txt, section 4.5 (Fig. 18) and conclusion, section 5"
  robots_differ:
    claim: "Different robots learn different avoidance directions (one goes right, the other left), both succeed"
    source: "001_35fba935060f4212.txt, section 4.4, Figs. 14-15"
  after_faster:
    claim: "After learning the robot finishes the obstacle task no slower than before (Table 2: 15->7, 9->5, 7->7 s)"
    source: "001_35fba935060f4212.txt, Table 2, section 4.5"
  alpha_025_fails:
    claim: "With alpha = 0.25 the robot cannot learn to avoid obstacles"
    source: "001_35fba935060f4212.txt, section 4.5, Fig. 18 (a)-(b)"
  higher_alpha_faster:
    claim: "A higher learning rate gives a shorter time to finish the task (before learning: 15, 9, 7 s for alpha 0.5, 0.75, 1)"
    source: "001_35fba935060f4212.txt, Table 2, section 4.5"
  higher_alpha_more_reward:
    claim: "A bigger learning rate collects a bigger total reward"
    source: "001_35fba935060f4212.txt, section 4.5, Fig. 19"
  search_negative:
    claim: "Search-target learning collects mostly negative rewards"
    source: "001_35fba935060f4212.txt, section 4.6; conclusion, section 5"
  search_faster_later:
    claim: "After some trials the robot reaches the target in fewer iterations than before"
    source: "001_35fba935060f4212.txt, section 4.6, Fig. 21"
  navigation_succeeds:
    claim: "With learned obstacle avoidance inside subsumption the robot avoids the obstacles (after some learning) and reaches the target"
    source: "001_35fba935060f4212.txt, section 4.7, Fig. 22"
