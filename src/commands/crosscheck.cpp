#include "commands/crosscheck.hpp"

#include "commands/failure.hpp"
#include "io/output_schema.hpp"
#include "io/walker_file.hpp"

namespace pdw::commands {

CrosscheckResult crosscheck(const CrosscheckRequest& r, const Note& note) {
  try {
    evolve::validate(r.settings);
  } catch (const std::invalid_argument& e) {
    bad_request(field("dts") + ": " + e.what());  // pdw says "pdw: " before it
  }
  std::vector<io::WalkerFile> files;
  for (const auto& path : r.walkers) {
    try {
      files.push_back(io::load_walker_file(path, r.allow_out_of_range));
    } catch (const io::NotAGeneWalker& e) {
      bad_request("pdw crosscheck: " + path + ": " + e.what() +
                  ": crosscheck compares a gene walker's two models (the ODE walker and the exact model), and a " + e.model +
                  " walker has one");
    }
  }
  CrosscheckResult result;
  for (std::size_t i = 0; i < files.size(); ++i) {
    for (const auto& w : files[i].warnings) say(note, "warning: " + w);
    say(note, r.walkers[i]);
    try {
      result.walkers.push_back({r.walkers[i], evolve::crosscheck_walker(files[i].walker, r.settings)});
    } catch (const std::invalid_argument& e) {
      bad_request(r.walkers[i] + ": " + e.what());
    }
  }
  result.table = io::crosscheck_table(result.walkers);
  if (!r.out.empty()) {
    io::write_crosscheck_files(r.out, result.walkers, r.settings);
    namespace file = io::schema::file;
    result.written = {r.out / file::crosscheck_json, r.out / file::crosscheck_csv};
  }
  return result;
}

}  // namespace pdw::commands
