// ROS adapter placeholder
