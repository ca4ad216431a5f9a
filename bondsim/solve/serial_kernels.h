#pragma once
// Optimised replacements for the serial N_Vector kernels IDA uses on every step and at
// every output time.  Debian's SUNDIALS 6.4 libraries are compiled without optimisation
// (-O0: each local lives on the stack), which makes IDA's vector operations about six
// times slower than the same loops compiled here (bench/multibody measured IDA's own
// library at over half of an IRB 1600 run).  The replacements compute the same
// quantities by the same formulas (a linear combination of more than two vectors may
// round differently in the last bit: it adds them pairwise); installed on the vector
// IDA is initialised with, they reach every vector IDA clones from it.  Install them
// after N_VEnableFusedOps_Serial, which would put the library's own back.

#include <nvector/nvector_serial.h>

namespace bondsim::solve {

void use_compiled_serial_kernels(N_Vector v);

}  // namespace bondsim::solve
