#include "app/field_flags.hpp"

#include <algorithm>
#include <map>

#include "core/field_error.hpp"

namespace pdw::app {
namespace {

// Per command name: field -> flag, for the flags not named after their fields.
std::map<std::string, std::map<std::string, std::string>>& renamed() {
  static std::map<std::string, std::map<std::string, std::string>> flags;
  return flags;
}

// "--start-slope" for start_slope, when `command` has it.
std::string own_flag(const CLI::App& command, const std::string& name) {
  std::string flag = "--" + name;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return command.get_option_no_throw(flag) ? flag : std::string();
}

}  // namespace

void flag_sets_field(const CLI::App& command, const std::string& flag, const std::string& field) {
  renamed()[command.get_name()][field] = flag;
}

std::string flag_of(const CLI::App* command, const std::string& field) {
  if (!command) return field;
  if (const auto c = renamed().find(command->get_name()); c != renamed().end())
    if (const auto f = c->second.find(field); f != c->second.end()) return f->second;
  if (const auto dot = field.rfind('.'); dot != std::string::npos) {
    const std::string flag = own_flag(*command, field.substr(dot + 1));
    return flag.empty() ? field : field + " / " + flag;
  }
  const std::string flag = own_flag(*command, field);
  return flag.empty() ? field : flag;
}

std::string flag_message(const std::exception& e, const CLI::App* command) {
  return message_text_of(e, [command](const std::string& field) { return flag_of(command, field); });
}

}  // namespace pdw::app
