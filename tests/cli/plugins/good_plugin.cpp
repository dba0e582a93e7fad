// A tiny estimator plug-in for the --plugin tests: "plugin_cog", the static CoG written here
// (lengths -> joints -> mass centre), built as a module against the headers only.
#include <memory>

#include "estimation/estimator_base.h"
#include "estimation/estimator_factory.h"
#include "estimation/plugin.h"
#include "estimation/point_mass_zmp.h"

namespace {

class PluginCog final : public tiplab::EstimatorBase {
 public:
  PluginCog(const tiplab::ExcavatorKinematics& kin, const tiplab::EstimatorParams& p)
      : EstimatorBase(kin, p) {}
  tiplab::Estimate update(const tiplab::SensorSample& sample) override {
    tiplab::CylinderState c;
    c.length = sample.length;
    const auto joints = kin_.jointsFromCylinders(c);
    if (!joints.ok()) return invalid(sample.time);
    mk_.setPosture(joints.value, sample.swing.angle);
    const Eigen::Vector3d com = mk_.calcCentreOfMass();
    return finish(sample.time, com.head<2>(),
                  total_mass_ * Eigen::Vector3d(0, 0, -tiplab::kStandardGravity), com.z());
  }
  void reset() override { resetBase(); }
  const char* name() const override { return "plugin_cog"; }
};

void Register() {
  tiplab::EstimatorEntry e;
  e.name = PLUGIN_ESTIMATOR_NAME;  // "plugin_cog"; "cog" for the duplicate-name plug-in
  e.param_sections = tiplab::kParamWarning;
  e.make = [](const tiplab::ExcavatorKinematics& kin, const tiplab::EstimatorParams& p) {
    return std::unique_ptr<tiplab::Estimator>(new PluginCog(kin, p));
  };
  tiplab::RegisterEstimator(e);
}

}  // namespace

TIPLAB_PLUGIN(Register)
