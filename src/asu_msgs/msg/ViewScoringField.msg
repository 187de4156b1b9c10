# The planner's view scoring field (asu_planner_node, topic planner/vsf), published after every
# replanning: for every safe view position, per camera azimuth bin, the stored information gain
# and the score F including the movement term from the robot's position at that time.
std_msgs/Header header          # frame_id = map
float64 cell_m                  # position cell size (0.4 m); cell i covers [i * cell_m, (i + 1) * cell_m)
uint16 azimuth_bins             # bin b is the camera azimuth b * 2 pi / azimuth_bins (map frame)
float64 camera_height_m
int32[] positions               # x, y pairs of position cell indices
float32[] gain                  # positions x azimuth_bins, row-major: frontier_weight * V + sum I
float32[] score                 # positions x azimuth_bins: F (0 where unreachable)
float32[] travel_distance_m     # per position: distance the robot must drive (inf: unreachable)
int32 nbv_position_index        # index into positions of the chosen NBV (-1: none)
uint16 nbv_bin
