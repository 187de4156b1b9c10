#include "asu_sim/simulator.h"
