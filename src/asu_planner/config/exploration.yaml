# Parameters of the other nodes for the exploration demo and the system test (scripts/demo.sh
# loads each section into its node's namespace). The planner's are in planner.yaml.
asu_sim:
  real_time_factor: 1.0
  # The robot is placed in the open, as an operator would: the camera (1 m up, horizontal)
  # cannot see low obstacles within ~1.5 m of itself.
  start_clearance_m: 0.8
asu_fusion: {}
asu_occupancy: {}
asu_semantic: {}
asu_sim_referee:
  rate_hz: 1.0
