# Parameters of the other nodes for the exploration demo and the system test (scripts/demo.sh
# loads each section into its node's namespace). The planner's are in planner.yaml.
asu_sim:
  real_time_factor: 1.0
asu_fusion: {}
asu_occupancy: {}
asu_semantic: {}
asu_sim_referee:
  rate_hz: 1.0
