#include "rig/closed_loop.h"

namespace mexi {

namespace {
RigSpec SpecOf(const Scenario& scenario, const RunConfig& config, const ServoBusOptions& bus_options,
               const std::string& model_path, const std::string& data_dir, const std::string& out_dir,
               const std::string& camera, const GlContextFactory& make_gl) {
  RigSpec spec;
  spec.scenario = &scenario;
  spec.config = config;
  spec.bus = bus_options;
  spec.model_path = model_path;
  spec.data_dir = data_dir;
  spec.out_dir = out_dir;
  spec.camera = camera;
  spec.make_gl = make_gl;
  return spec;
}
}  // namespace

ClosedLoop::ClosedLoop(const Scenario& scenario, const RunConfig& config, const ServoBusOptions& bus_options,
                       const std::string& model_path, const std::string& data_dir, const std::string& out_dir,
                       const std::string& camera, const GlContextFactory& make_gl)
    : ClosedLoop(SpecOf(scenario, config, bus_options, model_path, data_dir, out_dir, camera, make_gl)) {}

ClosedLoop::ClosedLoop(const RigSpec& spec) : rig_(AssembleRig(spec)), loop_(rig_->FullLoop(), rig_->tick_s()) {}

}  // namespace mexi
