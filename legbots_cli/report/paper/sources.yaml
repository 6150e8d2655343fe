# The papers legbots reproduces, as reports cite them.  Text source: the seed extraction named by `seed_file`
# (/work/shared/seeds/README.md); fields the extraction does not give are said to be missing, not guessed.
001_35fba935060f4212.txt:
  authors: "H. Wicaksono et al."
  title: "Behaviors Coordination and Learning on Autonomous Navigation of Physical Robot"
  venue: "TELKOMNIKA (Telecommunication, Computing, Electronics and Control) 9(3), 473-482"
  year: 2011
002_8da5b2c7d04f2746.txt:
  authors: "H. Wicaksono et al."
  title: "Behaviors Coordination and Learning on Autonomous Navigation of Physical Robot (second, partial extraction)"
  venue: "TELKOMNIKA 9(3), 473-482"
  year: 2011
003_0efb416e21d204ad.txt:
  authors: "author not named in the extraction"
  title: "Design, Implementation and Control of a Hexapod Robot Using Reinforcement Learning Approach (SiWaReL)"
  venue: "MSc thesis in Mechatronics, Sharif University of Technology, International Campus, Kish Island, Iran"
  year: 2013
000_c9ea17c6a866ab49.txt:
  authors: "Prihastono et al."
  title: "Autonomous Five Legs Rescue Robot Navigation in Cluttered Environment"
  venue: "venue not given in the extraction"
  year: 2012
