#include "commands/certify.hpp"

#include "commands/failure.hpp"
#include "commands/walker_input.hpp"
#include "io/certificate_json.hpp"
#include "io/output_schema.hpp"
#include "io/walker_file.hpp"

namespace pdw::commands {

namespace {

evolve::ModelWalk model_walk(const models::Model& model, int steps) {
  models::Walk w = model.walk(steps);
  return {std::move(w.series), std::move(w.map), std::move(w.exact)};
}

// A walker of one model, its walk at the model's settings and at tighter ones.  The exact model
// keeps the words its certificates have always had.
evolve::OneModel one_model(const models::Model& model, const evolve::CertifySettings& s) {
  evolve::OneModel m;
  if (model.name() == "mechanism") {
    m.name = "exact";
    m.words = "exact model";
    m.implementation = "a mechanism: the exact model only";
  } else {
    m.name = model.name();
    m.words = model.name() + " model";
    m.implementation = "a " + model.name() + ": the " + model.name() + " model only";
  }
  m.analysis = model.analysis_defaults();
  const std::vector<std::string> coordinates = model.section_coordinates();
  m.knee_on_stop_is_one_sided = coordinates.size() == 6 && coordinates[2] == "swing_knee" && coordinates[5] == "swing_knee_rate";
  const std::unique_ptr<models::Model> tight = model.tightened({s.tolerance_factor, s.max_step_factor});
  m.nominal = model_walk(model, s.steps);
  m.tight = model_walk(*tight, s.steps);
  m.tight_settings = tight->numerical_settings();
  return m;
}

// The file's own model says which certificate: a gene walker has two implementations (the ODE
// walker and the exact model), every other walker one (a mechanism file: the exact model).
evolve::Certificate certificate_of(const CertifyRequest& r, const Note& note) {
  const std::unique_ptr<models::Model> model = open_model(r.walker, {}, note);  // its warnings said once, here
  if (model->name() == "ode_walker")
    return evolve::certify_walker(io::load_walker_file(r.walker.file, r.walker.allow_out_of_range).walker, r.settings);
  return evolve::certify_one_model(one_model(*model, r.settings), r.settings);
}

}  // namespace

CertifyResult certify(const CertifyRequest& r, const Note& note) {
  CertifyResult result{certificate_of(r, note), {}};
  if (!r.out.empty()) {
    io::write_certificate(r.out, result.certificate);
    result.written = {r.out / io::schema::file::certificate_json};
  }
  return result;
}

}  // namespace pdw::commands
