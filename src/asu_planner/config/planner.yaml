# asu_planner_node parameters (the defaults; README.md explains each). Load with
#   rosparam load planner.yaml /asu_planner
# before `rosrun asu_planner asu_planner_node` (scripts/demo.sh does).
objective: combined          # combined | occupancy_only | semantic_only | nearest_frontier
path: field_guided           # field_guided | dijkstra
camera: pan                  # pan | fixed_forward
nbv_strategy: greedy         # greedy (argmax F = G L) | tour (first cluster of a tour over the view clusters)
tour_region_m: 2.4           # tour: view clusters group the views of 2.4 m squares (split by walls)
tour_gain_fraction: 0.8      # tour: views with gain >= this share of the best reachable view's
tour_max_clusters: 24        # tour: the most valuable clusters at most
alpha: 1.0                   # weight of the semantic information (paper: 1.0)
beta: 0.3                    # weight of the geometric information (paper: 0.3)
frontier_weight: 1.0         # weight of the frontier visibility V
movement_form: multiply      # multiply (F = G L) | divide (the paper's printed eq. 7) | none
movement_sigma_m: 8.0        # sigma of L = exp(-d^2 / 2 sigma^2), d = travel distance
vsf_cell_m: 0.4
azimuth_bins: 36
view_clearance_m: 0.35       # views only this far from obstacles
robot_radius_m: 0.2
path_margin_m: 0.05          # the path keeps robot_radius_m + path_margin_m
lattice_cell_m: 0.2
eta: 500.0
field_weight: 0.9
max_linear_speed_mps: 0.3
max_camera_rate_radps: 0.6981  # 40 deg/s
stop_information: 150.0      # total remaining information (nats) that ends the run
min_view_score: 1.0          # no view scoring this much: done
stall_window_s: 120.0        # done when the remaining information fell and the known volume grew by less than
stall_fraction: 0.02         #   stall_fraction in stall_window_s (0 = off)
low_gain_fraction: 0.1       # done when for stall_window_s no reachable view's gain reached this share of the run's best (0 = off)
control_rate_hz: 10.0
