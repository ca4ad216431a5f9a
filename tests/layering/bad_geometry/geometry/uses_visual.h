#include <visual/mesh/mesh.h>
