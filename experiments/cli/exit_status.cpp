#include "experiments/cli/exit_status.hpp"

#include <exception>
#include <new>
#include <stdexcept>

#include "core/config/robot_problems.hpp"
#include "core/config/yaml_reader.hpp"
#include "experiments/cli/exit_codes.hpp"
#include "experiments/output/output_folder.hpp"

namespace pedilab {

std::string one_line(std::string text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n' || c == '\r') {
      while (i + 1 < text.size() && (text[i + 1] == '\n' || text[i + 1] == '\r')) ++i;
      if (i + 1 < text.size()) out += "; ";
    } else {
      out += c;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return out.empty() ? "(no message)" : out;
}

ExitReport report_current_exception() {
  try {
    throw;
  } catch (const RobotRefused& e) {  // one line per problem
    std::string lines;
    for (const std::string& p : e.problems()) lines += (lines.empty() ? "" : "\n") + one_line(p);
    return {kExitBadInput, lines};
  } catch (const ConfigError& e) {
    return {kExitBadInput, one_line(e.what())};
  } catch (const OutputFolderRefused& e) {
    return {kExitBadInput, one_line(e.what())};
  } catch (const std::invalid_argument& e) {  // InvalidCommand, OptionError, refused combinations
    return {kExitBadInput, one_line(e.what())};
  } catch (const std::bad_alloc&) {
    return {kExitFailure, "out of memory"};
  } catch (const std::exception& e) {
    return {kExitFailure, one_line(e.what())};
  } catch (...) {
    return {kExitFailure, "unknown error (an exception that is not a std::exception)"};
  }
}

int run_guarded(const std::string& prefix, std::ostream& err, const std::function<int()>& command,
                bool report_refusals) {
  try {
    return command();
  } catch (...) {
    const ExitReport r = report_current_exception();
    if (r.status != kExitBadInput || report_refusals) {
      std::size_t from = 0;  // each line of the message prefixed (a refused robot's problems)
      for (std::size_t to; (to = r.message.find('\n', from)) != std::string::npos; from = to + 1) {
        err << prefix << ": " << r.message.substr(from, to - from) << '\n';
      }
      err << prefix << ": " << r.message.substr(from) << std::endl;
    }
    return r.status;
  }
}

}  // namespace pedilab
