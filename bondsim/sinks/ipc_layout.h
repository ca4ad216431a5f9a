#pragma once
// How a model's ipc block (the paper's IPC ring) maps onto the co-simulation protocol
// (docs/protocol.md), by the names the model gives its signals:
//   send NAME_UNIT = expr;      a joint value; the unit is the suffix after the last '_'
//                               (q1_rad -> "rad"), checked by the visualizer's handshake
//   receive PROBE_x_mm;         coordinate x (y, z) of probe PROBE, in mm
//   receive contact PAIR;       the first four points of contact pair PAIR and the point
//                               count, as the signals PAIR_d_mm ... PAIR_points,
//                               PAIR_2_d_mm ... PAIR_4_nz (contact_signals.h)
// So `receive Point1_x_mm` asks for probe Point1 and becomes the result column of the
// same name.  A name that does not follow these forms is a located model error.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bondsim/dae/analysis.h"
#include "ipc/protocol/messages.h"

namespace bondsim::sinks {

struct IpcLayout {
  struct Receive {
    std::uint32_t input = 0;  // index into the model's inputs
    std::size_t probe = 0;    // index into `probes`, or into `contacts` when contact
    int axis = 0;             // probe: 0 x, 1 y, 2 z; contact: the signal, an index into kContactSignalSuffixes
    bool contact = false;
  };
  std::vector<ipc::Signal> signals;  // in the model's send order
  std::vector<std::string> probes;   // distinct, in order of first use
  std::vector<std::string> contacts; // the contact pairs asked for, in the model's order
  std::vector<Receive> receives;     // in the model's receive order
};

// Throws SourceError (at the ipc block or the receive) for names that do not fit.
// Precondition: model.ipc has a value.
IpcLayout ipc_layout(const dae::IndexOneDae& model);

// For each of the model's inputs: whether the solved equations read it (an exchange
// that changes such an input must restart the integration; one that only feeds result
// columns need not).
std::vector<bool> inputs_read_by_equations(const dae::IndexOneDae& model);

}  // namespace bondsim::sinks
