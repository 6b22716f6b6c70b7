#pragma once
// Errors about the fields of a request, whoever made the request.  Below the front ends a field
// has neither a flag nor a keyword: a message names it as the request does, by its member's name
// (start_slope 0.5 lies outside slopes [0.1, 0.2]), and each front end names it its own way when
// it shows the message: pdw's CLI by the flag that sets the field (--start-slope 0.5 lies outside
// --slopes [0.1, 0.2], src/app/field_flags.hpp), the Python module by its keyword
// (python/src/bindings.hpp).  The message is kept as text and field names, so the names are
// replaced where they are, never searched for in the text.  How a command raises one:
// docs/reliability.md, "Errors about a field".

#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pdw {

// A message made of text and names of fields: `field("slopes") + " '" + text + "': expected ..."`.
// Plain text converts to a message that names no field.
class Message {
 public:
  // A field's name as a front end shows it (a flag, a keyword).
  using NameOf = std::function<std::string(const std::string& field)>;

  Message() = default;
  Message(std::string text) { *this += std::move(text); }  // NOLINT: implicit, plain text is a message
  Message(const char* text) : Message(std::string(text)) {}  // NOLINT

  static Message field(std::string name) {
    Message m;
    m.parts_.push_back({std::move(name), true});
    return m;
  }

  Message& operator+=(std::string text) {
    if (!text.empty()) parts_.push_back({std::move(text), false});
    return *this;
  }
  Message& operator+=(const char* text) { return *this += std::string(text); }
  Message& operator+=(const Message& more) {
    parts_.insert(parts_.end(), more.parts_.begin(), more.parts_.end());
    return *this;
  }
  friend Message operator+(Message a, const Message& b) { return a += b; }

  // The text, each field named by `name_of`; text() names each as the request does.
  std::string text(const NameOf& name_of) const {
    std::string t;
    for (const Part& p : parts_) t += p.is_field ? name_of(p.text) : p.text;
    return t;
  }
  std::string text() const {
    return text([](const std::string& f) { return f; });
  }

  // The fields named, in order; the first is the one the message is about.
  std::vector<std::string> fields() const {
    std::vector<std::string> names;
    for (const Part& p : parts_)
      if (p.is_field) names.push_back(p.text);
    return names;
  }

 private:
  struct Part {
    std::string text;
    bool is_field;
  };
  std::vector<Part> parts_;
};

inline Message field(std::string name) { return Message::field(std::move(name)); }

// What an exception whose message names fields keeps of it, for a front end to name them: the
// FieldError below, commands::Failure, render::VideoJobError.
class NamesFields {
 public:
  explicit NamesFields(Message message) : message_(std::move(message)) {}
  virtual ~NamesFields() = default;
  const Message& message() const { return message_; }
  // The field the error is about: the first its message names; empty for none.
  std::string field() const {
    const auto names = message_.fields();
    return names.empty() ? std::string() : names.front();
  }

 private:
  Message message_;
};

// A request's field whose value is wrong, or missing.  what() names the fields as the request does.
struct FieldError : std::invalid_argument, NamesFields {
  explicit FieldError(const Message& message) : std::invalid_argument(message.text()), NamesFields(message) {}
};

// A request, fine in itself, that what it meets refuses: a resume of a run made with other
// settings, more MPI ranks than individuals.
struct FieldRefused : std::runtime_error, NamesFields {
  explicit FieldRefused(const Message& message) : std::runtime_error(message.text()), NamesFields(message) {}
};

// `e`'s message: the one with field names when `e` keeps one, else its what() as plain text.
inline Message message_of(const std::exception& e) {
  if (const auto* named = dynamic_cast<const NamesFields*>(&e)) return named->message();
  return std::string(e.what());
}

// `e`'s message with its fields named by `name_of`.
inline std::string message_text_of(const std::exception& e, const Message::NameOf& name_of) {
  return message_of(e).text(name_of);
}

}  // namespace pdw
