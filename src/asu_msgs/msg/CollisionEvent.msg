# A contact between the robot's chassis and the scene, published when a collision starts.
std_msgs/Header header          # stamp = sim time, frame_id = map
geometry_msgs/Point position    # contact point in the map frame (m)
uint16 instance_id              # scene object that was hit (0 = unknown)
uint16 class_id                 # its class (asu_core class catalog)
string object_name
uint32 total_collisions         # collisions counted since the last reset
