#include "commands/certify.hpp"

#include "io/certificate_json.hpp"
#include "io/output_schema.hpp"
#include "io/walker_file.hpp"

namespace pdw::commands {

CertifyResult certify(const CertifyRequest& r) {
  const io::WalkerFile file = io::load_walker_file(r.walker.file, r.walker.allow_out_of_range);
  CertifyResult result{evolve::certify_walker(file.walker, r.settings), {}};
  if (!r.out.empty()) {
    io::write_certificate(r.out, result.certificate);
    result.written = {r.out / io::schema::file::certificate_json};
  }
  return result;
}

}  // namespace pdw::commands
