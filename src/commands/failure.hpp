#pragma once
// How a command function says it could not do what was asked.  Two kinds, because the caller
// answers them differently (pdw exits 2 for a bad request, 1 for work that did not succeed):
// a request whose value is wrong ("slopes '0.2': slope 0.2 out of range for the simplest model,
// ..."), or a request that is fine but whose work ends without the result (no orbit at the first
// slope, a walker that falls before the filmstrip's step, a gait that is not certified).  The
// message names the input, the value and what was expected; an input that is a field of the request
// is named as the request names it (core/field_error.hpp: `field("slopes")`), for the caller to
// name it its way (pdw names the flag).  Errors of the libraries below (a bad walker file, a bad
// config) pass through unchanged.

#include <stdexcept>
#include <string>

#include "core/field_error.hpp"

namespace pdw::commands {

struct Failure : std::runtime_error, NamesFields {
  enum class Kind { bad_request, unsuccessful };
  Failure(Kind k, const Message& message) : std::runtime_error(message.text()), NamesFields(message), kind(k) {}
  Kind kind;
};

[[noreturn]] inline void bad_request(const Message& message) { throw Failure(Failure::Kind::bad_request, message); }
[[noreturn]] inline void unsuccessful(const Message& message) { throw Failure(Failure::Kind::unsuccessful, message); }

}  // namespace pdw::commands
