// The dry run: every plate of the `solid` section stepping on its own (no
// fluid, no contact), driven by the application's time loop.
#include <limits>
#include <ostream>
#include <string>

#include "seiche/core/config.h"
#include "seiche/core/state.h"
#include "seiche/solid/solid.h"

namespace seiche::solid {

namespace {

class DryModel final : public Model {
 public:
  explicit DryModel(std::vector<std::shared_ptr<PlateSystem>> plates) : plates_(std::move(plates)) {}

  double stable_dt() const override {
    double dt = std::numeric_limits<double>::infinity();
    for (const auto& p : plates_) dt = std::min(dt, p->stable_dt());
    return dt;
  }
  void step(double t, double dt) override {
    for (auto& p : plates_) p->step(t, dt);
  }
  void record(TimeSeriesSink& out) const override {
    for (const auto& p : plates_) p->record(out);
  }
  std::vector<Snapshot> snapshots() const override {
    std::vector<Snapshot> all;
    for (const auto& p : plates_)
      for (auto& s : p->snapshots()) all.push_back(std::move(s));
    return all;
  }
  void describe(std::ostream& os) const override {
    os << "solid: " << plates_.size() << " plate" << (plates_.size() == 1 ? "" : "s") << " (dry run)\n";
    for (const auto& p : plates_) p->describe(os);
  }
  void finish(MetaSink& meta, const std::vector<double>& time,
              const std::vector<std::pair<std::string, std::vector<double>>>& series) const override {
    for (const auto& p : plates_) p->finish(meta, time, series);
  }
  void save_state(StateArchive& out, const std::string& prefix) const override {
    for (std::size_t k = 0; k < plates_.size(); ++k) plates_[k]->save_state(out, prefix + "plate" + std::to_string(k) + ".");
  }
  void restore_state(const StateArchive& in, const std::string& prefix) override {
    for (std::size_t k = 0; k < plates_.size(); ++k) plates_[k]->restore_state(in, prefix + "plate" + std::to_string(k) + ".");
  }

 private:
  std::vector<std::shared_ptr<PlateSystem>> plates_;
};

}  // namespace

std::vector<std::shared_ptr<PlateSystem>> build_plates(const SolidParams& params, const SceneCommon& common) {
  std::vector<std::shared_ptr<PlateSystem>> plates;
  for (int i = 0; i < static_cast<int>(params.plates.size()); ++i) {
    auto p = std::make_shared<PlateSystem>(params, i, common);
    p->initialize();
    plates.push_back(std::move(p));
  }
  return plates;
}

std::vector<std::shared_ptr<PlateSystem>> build_plates(const ConfigNode& solid_section,
                                                       const SceneCommon& common) {
  return build_plates(read_solid_params(solid_section, common), common);
}

std::unique_ptr<Model> build_dry_model(const SolidParams& params, const SceneCommon& common) {
  return std::make_unique<DryModel>(build_plates(params, common));
}

std::unique_ptr<Model> build_dry_model(const ConfigNode& solid_section, const SceneCommon& common) {
  return build_dry_model(read_solid_params(solid_section, common), common);
}

}  // namespace seiche::solid
