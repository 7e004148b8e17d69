#include "info_command.h"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>

#include "bondsim/bondgraph/model_error.h"
#include "csv_writer.h"
#include "model_loading.h"

namespace bondsim::cli {

std::string jsonString(const std::string& text) {
  std::string s = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        s += "\\\"";
        break;
      case '\\':
        s += "\\\\";
        break;
      case '\n':
        s += "\\n";
        break;
      case '\t':
        s += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          s += buf;
        } else {
          s += c;
        }
    }
  }
  return s + "\"";
}

namespace {

// a json array of strings
std::string jsonList(const std::vector<std::string>& items) {
  std::string s = "[";
  for (size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + jsonString(items[i]);
  return s + "]";
}

void printJson(const std::string& name, const dae::ModelInfo& info, std::ostream& out) {
  out << "{\n  \"model\": " << jsonString(name) << ",\n"
      << "  \"differential_equations\": " << info.differentialEquations << ",\n"
      << "  \"algebraic_equations\": " << info.algebraicEquations << ",\n"
      << "  \"size\": " << jsonString(info.sizeReport) << ",\n"
      << "  \"flat_size\": " << jsonString(info.flatSizeReport) << ",\n"
      << "  \"eliminated_variables\": " << info.eliminatedVariables << ",\n"
      << "  \"jacobian_nonzeros\": " << info.jacobianNonZeros << ",\n"
      << "  \"event_functions\": " << info.eventFunctions << ",\n"
      << "  \"explicit_equations\": " << info.explicitEquations << ",\n"
      << "  \"uncontrolled_states\": " << info.uncontrolledStates << ",\n"
      << "  \"untested_algebraics\": " << info.untestedAlgebraics << ",\n"
      << "  \"quadratures\": " << info.quadratures << ",\n"
      << "  \"time_signals\": " << info.timeSignals << ",\n"
      << "  \"structural_index\": " << info.structuralIndex << ",\n"
      << "  \"differentiated_equations\": " << jsonList(info.differentiatedEquations) << ",\n"
      << "  \"dummy_derivatives\": " << jsonList(info.dummyDerivatives) << ",\n"
      << "  \"derivative_causality\": " << jsonList(info.derivativeCausality) << ",\n"
      << "  \"algebraic_loops\": [";
  for (size_t i = 0; i < info.algebraicLoops.size(); ++i) {
    const auto& loop = info.algebraicLoops[i];
    out << (i ? "," : "") << "\n    {\"components\": " << jsonList(loop.components)
        << ", \"unknowns\": " << jsonList(loop.unknowns) << "}";
  }
  out << (info.algebraicLoops.empty() ? "],\n" : "\n  ],\n") << "  \"states\": [";
  for (size_t i = 0; i < info.states.size(); ++i) {
    const auto& s = info.states[i];
    out << (i ? "," : "") << "\n    {\"name\": " << jsonString(s.name)
        << ", \"component\": " << jsonString(s.component)
        << ", \"initial\": " << formatCsvNumber(s.initialValue) << "}";
  }
  out << "\n  ],\n  \"start_guesses\": [";
  for (size_t i = 0; i < info.startGuesses.size(); ++i) {
    const auto& s = info.startGuesses[i];
    out << (i ? "," : "") << "\n    {\"name\": " << jsonString(s.name)
        << ", \"component\": " << jsonString(s.component)
        << ", \"guess\": " << formatCsvNumber(s.initialValue) << "}";
  }
  out << "\n  ],\n  \"causality\": [";
  for (size_t i = 0; i < info.causality.size(); ++i) {
    const auto& c = info.causality[i];
    out << (i ? "," : "") << "\n    {\"component\": " << jsonString(c.component)
        << ", \"port\": " << jsonString(c.port) << ", \"element\": " << c.element
        << ", \"effort_in\": " << (c.effortIn ? "true" : "false")
        << ", \"derivative\": " << (c.derivative ? "true" : "false") << "}";
  }
  out << "\n  ],\n  \"channels\": " << jsonList(info.channels)
      << ",\n  \"outputs\": " << jsonList(info.outputs) << ",\n  \"parameters\": [";
  for (size_t i = 0; i < info.parameters.size(); ++i) {
    const auto& p = info.parameters[i];
    out << (i ? "," : "") << "\n    {\"name\": " << jsonString(p.name)
        << ", \"value\": " << formatCsvNumber(p.value) << ", \"units\": " << jsonString(p.units)
        << "}";
  }
  out << "\n  ]\n}\n";
}

// "none" or "2: 3 unknowns (R1, R2, J0); ..."
std::string loopReport(const dae::ModelInfo& info) {
  if (info.algebraicLoops.empty()) return "none";
  std::string text = std::to_string(info.algebraicLoops.size()) + ":";
  for (std::size_t i = 0; i < info.algebraicLoops.size(); ++i) {
    const auto& loop = info.algebraicLoops[i];
    text += (i ? "; " : " ") + std::to_string(loop.unknowns.size()) + " unknowns (";
    for (std::size_t k = 0; k < loop.components.size(); ++k) {
      text += (k ? ", " : "") + loop.components[k];
    }
    text += ")";
  }
  return text;
}

// "1" or "2 before reduction; differentiated: ...; dummy derivatives: der(x) (component)"
std::string indexReport(const dae::ModelInfo& info) {
  if (info.structuralIndex == 0) return "not analysed (--no-index-reduction)";
  if (info.structuralIndex < 2) return "1 (no storage element in derivative causality)";
  std::string text =
      std::to_string(info.structuralIndex) + " before reduction, 1 after; differentiated:";
  for (std::size_t i = 0; i < info.differentiatedEquations.size(); ++i) {
    text += (i ? ", " : " ") + info.differentiatedEquations[i];
  }
  text += "; dummy derivatives:";
  for (std::size_t i = 0; i < info.dummyDerivatives.size(); ++i) {
    text += (i ? ", der(" : " der(") + info.dummyDerivatives[i] + ")";
  }
  text += "; in derivative causality:";
  for (std::size_t i = 0; i < info.derivativeCausality.size(); ++i) {
    text += (i ? ", " : " ") + info.derivativeCausality[i];
  }
  return text;
}

void printText(const std::string& name, const dae::ModelInfo& info, std::ostream& out) {
  out << "model: " << name << "\n"
      << "equations: " << info.sizeReport << "\n"
      << "before elimination: " << info.flatSizeReport << " (" << info.eliminatedVariables
      << " trivial variables eliminated)\n"
      << "jacobian: " << info.jacobianNonZeros << " non-zeros\n"
      << "events: " << info.eventFunctions << " root functions\n"
      << "output-only: " << info.explicitEquations << " explicit algebraic equations, "
      << info.uncontrolledStates << " integrators with error-control off (" << info.quadratures
      << " of them quadratures)\n"
      << "error test: " << info.untestedAlgebraics
      << " algebraic unknowns with kinks left out (abs, sqrt, modes; see modelling-semantics)\n"
      << "time alone: " << info.timeSignals
      << " integrators whose input reads only t, integrated apart (Gauss-Kronrod)\n"
      << "index: " << indexReport(info) << "\n"
      << "algebraic loops: " << loopReport(info) << "\n"
      << "states (" << info.states.size() << "):\n";
  for (const auto& s : info.states) {
    out << "  " << s.name << " = " << formatCsvNumber(s.initialValue) << "\n";
  }
  if (!info.startGuesses.empty()) {
    out << "start guesses (" << info.startGuesses.size() << "):\n";
    for (const auto& s : info.startGuesses)
      out << "  " << s.name << " ~ " << formatCsvNumber(s.initialValue) << "\n";
  }
  out << "channels (" << info.channels.size() << "):\n";
  for (const auto& c : info.channels) out << "  " << c << "\n";
  out << "outputs (" << info.outputs.size() << "):\n";
  for (const auto& o : info.outputs) out << "  " << o << "\n";
  out << "parameters (" << info.parameters.size() << "):\n";
  for (const auto& p : info.parameters) {
    out << "  " << p.name << " = " << formatCsvNumber(p.value)
        << (p.units.empty() ? "" : " [" + p.units + "]") << "\n";
  }
}

// one line per pass: seconds, work (nodes walked + matching entries), name; then the totals
void printTimings(double readSeconds, const dae::ModelInfo& info, std::ostream& out) {
  const auto line = [&out](double seconds, long long work, const std::string& name) {
    char text[64];
    std::snprintf(text, sizeof text, "%10.4f s %14lld  ", seconds, work);
    out << text << name << "\n";
  };
  out << "timings (seconds, work = expression nodes walked + matching entries read):\n";
  line(readSeconds, 0, "read model files");
  double total = readSeconds;
  long long work = 0;
  for (const auto& pass : info.passes) {
    line(pass.seconds, pass.work, pass.name);
    total += pass.seconds;
    work += pass.work;
  }
  line(total, work, "total");
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  out << "size: " << info.equationsBeforeElimination << " flat equations, " << info.sizeReport
      << "\npeak memory: " << usage.ru_maxrss << " KiB\n";
}

}  // namespace

int runInfo(const RunOptions& options, std::ostream& out, std::ostream& err) {
  if (options.json && options.timings) {
    err << "bondsim-cli: info takes --json or --timings, not both\n";
    return 2;
  }
  try {
    const auto start = std::chrono::steady_clock::now();
    const LoadedModel loaded = loadModel(options.model);
    const double readSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    dae::CompileOptions compile;
    compile.eliminateTrivialEquations = options.eliminate;
    compile.reduceIndex = options.reduceIndex;
    compile.parameterOverrides = options.overrides;
    const dae::CompiledModel compiled = compileLoaded(loaded, compile);
    const dae::ModelInfo info = compiled.info();
    if (options.json) {
      printJson(loaded.model.name, info, out);
    } else {
      printText(loaded.model.name, info, out);
    }
    if (options.timings) printTimings(readSeconds, info, out);
    return 0;
  } catch (const std::exception& e) {
    err << "bondsim-cli: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace bondsim::cli
