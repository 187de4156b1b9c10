# Status of asu_planner_node (planner/status), published after every planning cycle and on every
# state change. The telemetry bridge mirrors it to the ASU_PLANNER LCM channel.
std_msgs/Header header
string state                    # initial_scan, planning, moving, recovering, done, stuck, waiting
string reason                   # why done or stuck (or waiting: "no map yet", ...); empty otherwise
float64 total_entropy_nats      # remaining information I = alpha I_semantic + beta I_geometry
float64 coverage_fraction       # estimated observed fraction of the scene, in [0, 1]
string[] stage_names            # planning stages of the last cycle: entropy, vsf, nbv, astar, ...
float64[] stage_ms              # wall time of each stage in the last cycle (ms), parallel to stage_names
uint32 nbv_targets              # next best views chosen so far
uint32 nbv_reached              # of those, reached
