#pragma once
// One error type for bad input (docs/conventions.md "Errors"): files, command line, scene keys.
#include <stdexcept>
#include <string>

namespace focal {

/// Bad input: a file, a command-line option or a scene key that is wrong.
/// `source` names where it came from (a path, "command line", "scene.json"), `location`
/// where inside it (a line, a byte offset, a JSON path such as "dof.R"), `message` what
/// was expected and what was found. what() is "source:location: message".
class InputError : public std::runtime_error {
public:
  InputError(std::string source, std::string location, std::string message);
  InputError(std::string source, std::string message) : InputError(std::move(source), {}, std::move(message)) {}

  const std::string& source() const { return m_source; }
  const std::string& location() const { return m_location; }
  const std::string& message() const { return m_message; }

private:
  std::string m_source, m_location, m_message;
};

/// Bad input that would exceed a resource limit (memory cap, slice cap): exit code 3.
class ResourceLimitError : public InputError {
public:
  using InputError::InputError;
};

/// Exit codes of the focal command (docs/conventions.md "Errors").
enum class ExitCode : int { ok = 0, failure = 1, bad_input = 2, resource_limit = 3 };

} // namespace focal
