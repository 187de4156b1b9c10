#include "asu_sim/robot_physics.h"
