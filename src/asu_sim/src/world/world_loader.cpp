#include "asu_sim/world_loader.h"
