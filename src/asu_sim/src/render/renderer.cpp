#include "asu_sim/renderer.h"
