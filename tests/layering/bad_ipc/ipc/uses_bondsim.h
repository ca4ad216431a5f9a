#include "bondsim/dae/system.h"
