#pragma once
// What the tests of the command functions share: the shipped walkers and the tiny config, and a
// check that a call fails with the kind and the message asked for.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "commands/failure.hpp"

namespace pdw_test {

inline const std::string walkers = std::string(PDW_SOURCE_ROOT) + "/assets/walkers/";
inline const std::string tiny_toml = std::string(PDW_SOURCE_ROOT) + "/tests/app/tiny.toml";

// The call throws commands::Failure of `kind` whose message contains `message`.
inline ::testing::AssertionResult FailsWith(const std::function<void()>& call, pdw::commands::Failure::Kind kind,
                                           const std::string& message) {
  try {
    call();
  } catch (const pdw::commands::Failure& e) {
    if (e.kind != kind) return ::testing::AssertionFailure() << "wrong kind of failure: " << e.what();
    if (std::string(e.what()).find(message) == std::string::npos)
      return ::testing::AssertionFailure() << "message '" << e.what() << "' does not contain '" << message << "'";
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "no failure (expected '" << message << "')";
}

inline ::testing::AssertionResult IsBadRequest(const std::function<void()>& call, const std::string& message) {
  return FailsWith(call, pdw::commands::Failure::Kind::bad_request, message);
}

// A bad request whose message contains `message` and is about the request's field `field` (the
// first its message names, core/field_error.hpp): what a front end names by its flag or keyword.
inline ::testing::AssertionResult IsBadRequestAbout(const std::function<void()>& call, const std::string& field,
                                                    const std::string& message) {
  if (auto r = IsBadRequest(call, message); !r) return r;
  try {
    call();
  } catch (const pdw::commands::Failure& e) {
    if (e.field() != field) return ::testing::AssertionFailure() << "about field '" << e.field() << "', not '" << field << "'";
  }
  return ::testing::AssertionSuccess();
}

}  // namespace pdw_test
