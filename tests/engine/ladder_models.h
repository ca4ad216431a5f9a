#pragma once
// An RC ladder of N sections (series resistor R_k, then a capacitor C to the common
// return), grounded at its first end and open at its last, every capacitor charged to
// 1 V at the start, as model text written two ways: with an array of components and a
// loop, and with every section written out.  R_k = 1 + k / 100 (a vector parameter
// indexed by the section), C = 1e-3.

#include <string>

namespace bondsim::test {

inline std::string ladder_section() {
  return "component Section {\n"
         "  parameter R = 1;\n  parameter C = 1;\n  parameter q0 = 0;\n"
         "  port a;\n  port b out;\n"
         "  1 series;\n  R res (R);\n  0 node;\n  C cap (C = C, q0 = q0);\n"
         "  bond a -> series;\n  bond series -> res;\n  bond series -> node;\n  bond node -> cap;\n  bond node -> b;\n"
         "}\n";
}

inline std::string ladder_resistances(int n) {
  std::string v = "[";
  for (int k = 1; k <= n; ++k) v += (k > 1 ? ", " : "") + std::to_string(1.0 + k / 100.0);
  return v + "]";
}

inline std::string ladder_with_arrays(int n) {
  return ladder_section() + "model ladder {\n  parameter N = " + std::to_string(n) +
         ";\n  parameter Rv = " + ladder_resistances(n) +
         ";\n  Section s[N] (R = Rv, C = 1e-3, q0 = 1e-3);\n"
         "  Se ground (e = 0);\n  Sf open (f = 0);\n"
         "  bond ground -> s[1].a;\n"
         "  for i in 1:N-1 { bond s[i].b -> s[i+1].a; }\n"
         "  bond s[N].b -> open;\n"
         "  output v_first = s[1].cap.e;\n  output v_last = s[N].cap.e;\n}\n";
}

inline std::string ladder_by_hand(int n) {
  std::string m = ladder_section() + "model ladder {\n  parameter Rv = " + ladder_resistances(n) + ";\n";
  for (int k = 1; k <= n; ++k)
    m += "  Section s" + std::to_string(k) + " (R = Rv[" + std::to_string(k) + "], C = 1e-3, q0 = 1e-3);\n";
  m += "  Se ground (e = 0);\n  Sf open (f = 0);\n  bond ground -> s1.a;\n";
  for (int k = 1; k < n; ++k) m += "  bond s" + std::to_string(k) + ".b -> s" + std::to_string(k + 1) + ".a;\n";
  m += "  bond s" + std::to_string(n) + ".b -> open;\n";
  m += "  output v_first = s1.cap.e;\n  output v_last = s" + std::to_string(n) + ".cap.e;\n}\n";
  return m;
}

}  // namespace bondsim::test
