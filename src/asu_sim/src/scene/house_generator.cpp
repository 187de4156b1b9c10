#include "asu_sim/house_generator.h"
