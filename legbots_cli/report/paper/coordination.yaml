# Paper values of Wicaksono et al. (2011), "Behaviors Coordination and Learning on Autonomous Navigation of
# Physical Robot", TELKOMNIKA 9(3): the behaviour-coordination experiments (sections 4.1-4.3).
seed_file: 001_35fba935060f4212.txt
table1:
  source: "001_35fba935060f4212.txt, Table 1, section 4.1"
  note: "Home positions 'Position 1/2/3' of Table 1 are shown beside the arena's home1/home2/home3, a label only: the text does not place them (Fig. 9 is missing) and the reconstruction's homes are drawn in order by its generator; one run per cell (no spread given)."
  unit: s
  time_to_target_s:
    home1: {subsumption: 25, motor_schema: 20}
    home2: {subsumption: 47, motor_schema: 45}
    home3: {subsumption: 23, motor_schema: 14}
findings:
  motor_schema_faster:
    claim: "Motor schema reaches the target faster than subsumption from every home position"
    source: "001_35fba935060f4212.txt, Table 1 and section 4.1; conclusion, section 5"
  home2_slowest:
    claim: "Home position 2 takes longest for both coordinators (47 s and 45 s)"
    source: "001_35fba935060f4212.txt, Table 1 (read from the table, not stated in the text)"
  subsumption_moves_faster:
    claim: "The subsumption robot moves faster than the motor-schema robot"
    source: "001_35fba935060f4212.txt, section 4.2 (read from the experiment video, text only)"
  subsumption_sharper:
    claim: "The subsumption trajectory is sharp, not smooth: it turns more sharply than motor schema"
    source: "001_35fba935060f4212.txt, section 4.2, Figs. 11-12"
  tvo_subsumption_leaves_target:
    claim: "With target and obstacle near, subsumption avoids the obstacle and leaves the target, motor schema keeps the target"
    source: "001_35fba935060f4212.txt, section 4.3, Fig. 13"
  tvo_motor_schema_slower:
    claim: "In the target-versus-obstacle case the motor-schema robot moves slower"
    source: "001_35fba935060f4212.txt, section 4.3, Fig. 13 (text only)"
