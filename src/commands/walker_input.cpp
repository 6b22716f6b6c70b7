#include "commands/walker_input.hpp"

namespace pdw::commands {
namespace {

template <class File>
File said(File file, const Note& note) {
  for (const auto& w : file.warnings) say(note, "warning: " + w);
  return file;
}

}  // namespace

io::WalkerFile read_walker(const WalkerInput& input, const Note& note) {
  return said(io::load_walker_file(input.file, input.allow_out_of_range), note);
}

io::KneedWalkerFile read_kneed_walker(const WalkerInput& input, const Note& note) {
  return said(io::load_kneed_walker_file(input.file, input.allow_out_of_range), note);
}

std::unique_ptr<models::Model> open_model(const WalkerInput& input, models::OpenOptions options, const Note& note) {
  options.allow_out_of_range = input.allow_out_of_range;
  std::unique_ptr<models::Model> model = models::open_walker_file(input.file, options);
  for (const auto& w : model->warnings()) say(note, "warning: " + w);
  return model;
}

}  // namespace pdw::commands
