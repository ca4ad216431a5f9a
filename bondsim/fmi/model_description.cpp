#include "bondsim/fmi/model_description.h"

#include <charconv>
#include <map>

#include "bondsim/fmi/column_units.h"

namespace bondsim::fmi {

namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// Shortest text that reads back as the same double.
std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string attr(const char* name, const std::string& value) {
  return std::string(" ") + name + "=\"" + escaped(value) + "\"";
}

std::string unit_definition(const FmiUnit& u) {
  std::string base = "<BaseUnit";
  auto exp = [&](const char* n, int e) {
    if (e != 0) base += attr(n, std::to_string(e));
  };
  exp("kg", u.kg);
  exp("m", u.m);
  exp("s", u.s);
  exp("A", u.A);
  exp("K", u.K);
  exp("rad", u.rad);
  if (u.factor != 1.0) base += attr("factor", number(u.factor));
  return "    <Unit" + attr("name", u.name) + ">\n      " + base + "/>\n    </Unit>\n";
}

}  // namespace

std::string model_description_xml(const std::vector<FmuVariable>& variables, const DescriptionHeader& h) {
  std::map<std::string, FmiUnit> units;
  for (const auto& v : variables)
    if (v.causality == Causality::Output)
      if (auto u = column_unit(v.name)) units.emplace(u->name, *u);

  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<fmiModelDescription fmiVersion=\"2.0\"" + attr("modelName", h.model_name) + attr("guid", h.guid) +
       attr("description", h.description) +
       " generationTool=\"bondsim\" variableNamingConvention=\"flat\">\n";
  x += "  <CoSimulation" + attr("modelIdentifier", h.model_identifier) +
       " needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\""
       " canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\""
       " canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\""
       " canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"false\" providesDirectionalDerivative=\"false\"/>\n";
  if (!units.empty()) {
    x += "  <UnitDefinitions>\n";
    for (const auto& [name, u] : units) x += unit_definition(u);
    x += "  </UnitDefinitions>\n";
  }
  x += "  <LogCategories>\n    <Category name=\"logStatusError\" description=\"errors, with the model's FILE:LINE:COL\"/>\n"
       "    <Category name=\"logStatusWarning\" description=\"warnings of the model's analysis and initialisation\"/>\n"
       "  </LogCategories>\n";
  x += "  <DefaultExperiment startTime=\"0\"";
  if (h.stop_time) x += attr("stopTime", number(*h.stop_time));
  if (h.tolerance) x += attr("tolerance", number(*h.tolerance));
  if (h.step_size) x += attr("stepSize", number(*h.step_size));
  x += "/>\n  <ModelVariables>\n";
  for (std::size_t vr = 0; vr < variables.size(); ++vr) {
    const FmuVariable& v = variables[vr];
    x += "    <ScalarVariable" + attr("name", v.name) + attr("valueReference", std::to_string(vr));
    switch (v.causality) {
      case Causality::Output: {
        x += " causality=\"output\" variability=\"continuous\" initial=\"calculated\">\n      <Real";
        if (auto u = column_unit(v.name)) x += attr("unit", u->name);
        x += "/>\n";
        break;
      }
      case Causality::Input:
        x += " causality=\"input\" variability=\"continuous\">\n      <Real" + attr("start", number(v.start)) + "/>\n";
        break;
      case Causality::Parameter:
        x += " causality=\"parameter\" variability=\"fixed\" initial=\"exact\">\n      <Real" +
             attr("start", number(v.start)) + "/>\n";
        break;
    }
    x += "    </ScalarVariable>\n";
  }
  x += "  </ModelVariables>\n  <ModelStructure>\n";
  std::string outputs;
  for (std::size_t vr = 0; vr < variables.size(); ++vr)
    if (variables[vr].causality == Causality::Output)
      outputs += "      <Unknown" + attr("index", std::to_string(vr + 1)) + "/>\n";
  if (!outputs.empty()) {
    x += "    <Outputs>\n" + outputs + "    </Outputs>\n";
    x += "    <InitialUnknowns>\n" + outputs + "    </InitialUnknowns>\n";
  }
  x += "  </ModelStructure>\n</fmiModelDescription>\n";
  return x;
}

}  // namespace bondsim::fmi
