#include "visual/scene/scene.h"
