// The FMI 2.0 co-simulation functions of a bondsim FMU (binaries/linux64/<id>.so), over
// FmuInstance.  Every function catches every exception: a failure is fmi2Error (or
// fmi2Fatal for memory exhaustion) with its message, the model's FILE:LINE:COL where
// there is one, sent through the importer's logger.  Model-exchange functions are absent:
// the FMU declares co-simulation only.
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>

#include "bondsim/fmi/fmu_instance.h"
#include "fmi2Functions.h"

namespace {

using bondsim::fmi::FmuInstance;

struct Component {
  std::string name;
  fmi2CallbackFunctions callbacks{};
  bool logging = false;
  std::unique_ptr<FmuInstance> fmu;
};

struct StateBox {
  FmuInstance::State state;
};

void log(const fmi2CallbackFunctions* cb, const std::string& instance, fmi2Status status, const char* category,
         const std::string& message) {
  if (!cb || !cb->logger) return;
  // The logger takes a printf format.
  std::string text;
  for (char ch : message) {
    text += ch;
    if (ch == '%') text += '%';
  }
  cb->logger(cb->componentEnvironment, instance.c_str(), status, category, text.c_str());
}

void log(Component* c, fmi2Status status, const std::string& message) {
  if (status == fmi2OK && !c->logging) return;
  log(&c->callbacks, c->name, status, status == fmi2Warning ? "logStatusWarning" : "logStatusError", message);
}

// Runs f on the component; exceptions become fmi2Error (fmi2Fatal for bad_alloc) and
// the logger's message.
template <class F>
fmi2Status guarded(fmi2Component component, const char* function, F&& f) {
  auto* c = static_cast<Component*>(component);
  if (!c) return fmi2Error;
  try {
    f(*c);
    return fmi2OK;
  } catch (const std::bad_alloc&) {
    log(c, fmi2Fatal, std::string(function) + ": out of memory");
    return fmi2Fatal;
  } catch (const std::exception& e) {
    log(c, fmi2Error, e.what());
    return fmi2Error;
  } catch (...) {
    log(c, fmi2Error, std::string(function) + ": unknown failure");
    return fmi2Error;
  }
}

// "file:///a/b%20c" or "file:/a/b" -> "/a/b c".
std::string path_of_uri(std::string_view uri) {
  if (uri.substr(0, 5) != "file:")
    throw std::runtime_error("found resource location '" + std::string(uri) + "', expected a file: URI");
  uri.remove_prefix(5);
  if (uri.substr(0, 2) == "//") {
    uri.remove_prefix(2);
    const auto slash = uri.find('/');
    const std::string_view host = uri.substr(0, slash);
    if (!host.empty() && host != "localhost")
      throw std::runtime_error("found resource location on host '" + std::string(host) + "', expected a local file");
    uri.remove_prefix(slash == std::string_view::npos ? uri.size() : slash);
  }
  std::string path;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size()) {
      path += static_cast<char>(std::stoi(std::string(uri.substr(i + 1, 2)), nullptr, 16));
      i += 2;
    } else {
      path += uri[i];
    }
  }
  return path;
}

fmi2Status no_variables(fmi2Component c, const char* function, size_t nvr, const char* type) {
  return guarded(c, function, [&](Component&) {
    if (nvr > 0) throw std::runtime_error(std::string("found ") + function + " of " + std::to_string(nvr) +
                                          " variables, expected none: the FMU has no " + type + " variables");
  });
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t, const fmi2String[]) {
  return guarded(c, "fmi2SetDebugLogging", [&](Component& m) { m.logging = loggingOn != fmi2False; });
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions,
                              fmi2Boolean, fmi2Boolean loggingOn) {
  const std::string name = instanceName ? instanceName : "";
  try {
    if (fmuType != fmi2CoSimulation)
      throw std::runtime_error("found a model-exchange instantiation, expected co-simulation (the FMU has no "
                               "model-exchange interface)");
    if (!fmuResourceLocation) throw std::runtime_error("found no resource location, expected the FMU's resources/");
    auto c = std::make_unique<Component>();
    c->name = name;
    if (functions) c->callbacks = *functions;
    c->logging = loggingOn != fmi2False;
    Component* raw = c.get();
    c->fmu = std::make_unique<FmuInstance>(path_of_uri(fmuResourceLocation),
                                           [raw](const std::string& w) { log(raw, fmi2Warning, w); });
    if (fmuGUID && c->fmu->guid() != fmuGUID)
      throw std::runtime_error("found GUID " + std::string(fmuGUID) + ", expected " + c->fmu->guid() +
                               " (the model in resources/ does not match modelDescription.xml)");
    return c.release();
  } catch (const std::exception& e) {
    log(functions, name, fmi2Error, "logStatusError", e.what());
  } catch (...) {
    log(functions, name, fmi2Error, "logStatusError", "fmi2Instantiate: unknown failure");
  }
  return nullptr;
}

void fmi2FreeInstance(fmi2Component c) { delete static_cast<Component*>(c); }

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
  return guarded(c, "fmi2SetupExperiment", [&](Component& m) {
    m.fmu->setup_experiment(toleranceDefined ? std::optional<double>(tolerance) : std::nullopt, startTime,
                            stopTimeDefined ? std::optional<double>(stopTime) : std::nullopt);
  });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2EnterInitializationMode", [](Component& m) { m.fmu->enter_initialization(); });
}
fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2ExitInitializationMode", [](Component& m) { m.fmu->exit_initialization(); });
}
fmi2Status fmi2Terminate(fmi2Component c) {
  return guarded(c, "fmi2Terminate", [](Component& m) { m.fmu->terminate(); });
}
fmi2Status fmi2Reset(fmi2Component c) {
  return guarded(c, "fmi2Reset", [](Component& m) { m.fmu->reset(); });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
  return guarded(c, "fmi2GetReal", [&](Component& m) {
    for (size_t i = 0; i < nvr; ++i) value[i] = m.fmu->get_real(vr[i]);
  });
}
fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
  return guarded(c, "fmi2SetReal", [&](Component& m) {
    for (size_t i = 0; i < nvr; ++i) m.fmu->set_real(vr[i], value[i]);
  });
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2Integer[]) {
  return no_variables(c, "fmi2GetInteger", nvr, "Integer");
}
fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2Boolean[]) {
  return no_variables(c, "fmi2GetBoolean", nvr, "Boolean");
}
fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference[], size_t nvr, fmi2String[]) {
  return no_variables(c, "fmi2GetString", nvr, "String");
}
fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference[], size_t nvr, const fmi2Integer[]) {
  return no_variables(c, "fmi2SetInteger", nvr, "Integer");
}
fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference[], size_t nvr, const fmi2Boolean[]) {
  return no_variables(c, "fmi2SetBoolean", nvr, "Boolean");
}
fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference[], size_t nvr, const fmi2String[]) {
  return no_variables(c, "fmi2SetString", nvr, "String");
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, "fmi2GetFMUstate", [&](Component& m) {
    if (!state) throw std::runtime_error("found no place for the FMU state");
    auto* box = static_cast<StateBox*>(*state);
    if (box)
      box->state = m.fmu->get_state();  // overwrite the state given
    else
      *state = new StateBox{m.fmu->get_state()};
  });
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
  return guarded(c, "fmi2SetFMUstate", [&](Component& m) {
    if (!state) throw std::runtime_error("found no FMU state, expected one from fmi2GetFMUstate");
    m.fmu->set_state(static_cast<StateBox*>(state)->state);
  });
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, "fmi2FreeFMUstate", [&](Component&) {
    if (!state) return;
    delete static_cast<StateBox*>(*state);
    *state = nullptr;
  });
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate, size_t*) {
  return guarded(c, "fmi2SerializedFMUstateSize", [](Component&) {
    throw std::runtime_error("found fmi2SerializedFMUstateSize, expected no serialisation (canSerializeFMUstate is false)");
  });
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate, fmi2Byte[], size_t) {
  return guarded(c, "fmi2SerializeFMUstate", [](Component&) {
    throw std::runtime_error("found fmi2SerializeFMUstate, expected no serialisation (canSerializeFMUstate is false)");
  });
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte[], size_t, fmi2FMUstate*) {
  return guarded(c, "fmi2DeSerializeFMUstate", [](Component&) {
    throw std::runtime_error("found fmi2DeSerializeFMUstate, expected no serialisation (canSerializeFMUstate is false)");
  });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2ValueReference[], size_t, const fmi2Real[], fmi2Real[]) {
  return guarded(c, "fmi2GetDirectionalDerivative", [](Component&) {
    throw std::runtime_error("found fmi2GetDirectionalDerivative, expected none (providesDirectionalDerivative is false)");
  });
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[],
                                       const fmi2Real[]) {
  return guarded(c, "fmi2SetRealInputDerivatives", [](Component&) {
    throw std::runtime_error("found input derivatives, expected none (canInterpolateInputs is false: inputs hold "
                             "their value over a communication step)");
  });
}
fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t, const fmi2Integer[],
                                        fmi2Real[]) {
  return guarded(c, "fmi2GetRealOutputDerivatives", [](Component&) {
    throw std::runtime_error("found a request for output derivatives, expected none (maxOutputDerivativeOrder is 0)");
  });
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean) {
  return guarded(c, "fmi2DoStep",
                 [&](Component& m) { m.fmu->do_step(currentCommunicationPoint, communicationStepSize); });
}
fmi2Status fmi2CancelStep(fmi2Component c) {
  return guarded(c, "fmi2CancelStep", [](Component&) {
    throw std::runtime_error("found fmi2CancelStep, expected none: fmi2DoStep returns only when the step is done");
  });
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind, fmi2Status*) {
  return guarded(c, "fmi2GetStatus", [](Component&) {
    throw std::runtime_error("found fmi2GetStatus, expected none: fmi2DoStep never returns fmi2Pending");
  });
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind, fmi2Real*) {
  return guarded(c, "fmi2GetRealStatus", [](Component&) {
    throw std::runtime_error("found fmi2GetRealStatus, expected none: fmi2DoStep never returns fmi2Discard");
  });
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind, fmi2Integer*) {
  return guarded(c, "fmi2GetIntegerStatus", [](Component&) {
    throw std::runtime_error("found fmi2GetIntegerStatus, expected none");
  });
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind, fmi2Boolean*) {
  return guarded(c, "fmi2GetBooleanStatus", [](Component&) {
    throw std::runtime_error("found fmi2GetBooleanStatus, expected none: fmi2DoStep never returns fmi2Discard");
  });
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind, fmi2String*) {
  return guarded(c, "fmi2GetStringStatus", [](Component&) {
    throw std::runtime_error("found fmi2GetStringStatus, expected none");
  });
}

}  // extern "C"
