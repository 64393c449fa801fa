#include <focal/core/error.h>

namespace focal {

namespace {
std::string compose(const std::string& source, const std::string& location, const std::string& message) {
  std::string out = source;
  if (!location.empty()) out += (out.empty() ? "" : ":") + location;
  if (!out.empty()) out += ": ";
  return out + message;
}
} // namespace

InputError::InputError(std::string source, std::string location, std::string message)
    : std::runtime_error(compose(source, location, message)), m_source(std::move(source)),
      m_location(std::move(location)), m_message(std::move(message)) {}

} // namespace focal
