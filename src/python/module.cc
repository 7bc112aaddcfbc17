// mexi._mexi: the C++ engine seen from Python (docs/python.md). The pure-Python package
// (python/mexi/__init__.py) wraps what is bound here; this file only converts. The GIL is
// released while a tick or a run takes time (render, physics, perception, files).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <opencv2/core.hpp>
#include <spdlog/spdlog.h>

#include <cstdint>
#include <optional>
#include <string>

#include "common/input_error.h"
#include "common/whole_file.h"
#include "python/run_call.h"
#include "python/twin.h"
#include "rig/run_config.h"
#include "run/expectations.h"
#include "run/run_result.h"

namespace py = pybind11;

namespace mexi::python {

namespace {

const char* EyeName(Eye eye) {
  switch (eye) {
    case Eye::kLeft: return "left";
    case Eye::kRight: return "right";
    case Eye::kBoth: return "both";
    case Eye::kNone: break;
  }
  return nullptr;
}

py::dict PerceptDict(const Percept& p) {
  py::dict d;
  d["type"] = std::string(Name(p.type));
  d["strength"] = p.strength;
  d["azimuth"] = p.azimuth_rad;
  d["elevation"] = p.elevation_rad;
  d["distance"] = p.distance_m;
  d["box"] = py::make_tuple(p.box_x, p.box_y, p.box_w, p.box_h);
  d["center"] = py::make_tuple(p.image_x_px, p.image_y_px);
  const char* eye = EyeName(p.eye);
  d["eye"] = eye ? py::object(py::str(eye)) : py::object(py::none());
  d["track_id"] = p.track_id;
  d["missed_ticks"] = p.missed_ticks;
  return d;
}

// the last tick's record as plain Python values (what python/mexi wraps as a TickRecord)
py::dict RecordDict(const Twin& twin) {
  const TickRecord& r = twin.record();
  py::dict d;
  d["k"] = r.k;
  d["t"] = r.t_s;
  py::list percepts;
  for (const Percept& p : r.percepts.percepts) percepts.append(PerceptDict(p));
  d["percepts"] = percepts;
  py::dict servos;
  for (std::size_t s = 0; s < kServoCount; ++s) {
    py::dict servo;
    servo["target"] = r.commands.target_rad[s];
    servo["velocity"] = r.commands.velocity_rad_s[s];
    servo["position"] = r.position_rad[s];
    servo["pulse_us"] = r.pulse_us[s];
    servos[py::str(std::string(kServoNames[s]))] = servo;
  }
  d["servos"] = servos;
  py::list leds;
  for (const auto level : r.commands.led_level) leds.append(static_cast<int>(level));
  d["leds"] = leds;
  d["bus_ok"] = r.bus_status == BusStatus::kOk;
  d["bus_status"] = std::string(ToString(r.bus_status));
  if (r.speech) {
    py::dict speech;
    speech["opening"] = r.speech->opening;
    speech["speaking"] = r.speech->speaking;
    d["speech"] = speech;
  } else {
    d["speech"] = py::none();
  }
  py::dict times;
  times["render_s"] = r.times.render_s;
  times["perception_s"] = r.times.perception_s;
  times["model_s"] = r.times.model_s;
  times["speech_s"] = r.times.speech_s;
  times["firmware_s"] = r.times.firmware_s;
  times["physics_s"] = r.times.physics_s;
  d["times"] = times;
  py::dict signals;
  const auto values = twin.last_signals();
  const auto& names = twin.signal_names();
  for (std::size_t i = 0; i < values.size(); ++i) signals[py::str(names[i])] = values[i];
  d["signals"] = signals;
  return d;
}

// one eye as an (H, W, 3) uint8 BGR array: a read-only view of the record's image whose base
// holds a reference to the image's buffer (the memory stays valid; its pixels are the next
// tick's after the next step), or a copy of its own
py::array EyeArray(const cv::Mat& eye, bool copy) {
  if (eye.empty()) throw std::logic_error("no eye images before the first tick: call step() first");
  if (eye.type() != CV_8UC3) throw std::logic_error("the eye images are not 8-bit BGR");
  auto* keep = new cv::Mat(eye);  // shares the buffer (reference counted)
  py::capsule base(keep, [](void* p) { delete static_cast<cv::Mat*>(p); });
  py::array view(py::dtype::of<std::uint8_t>(), {eye.rows, eye.cols, 3},
                 {static_cast<py::ssize_t>(eye.step[0]), py::ssize_t{3}, py::ssize_t{1}}, keep->data, base);
  if (copy) return py::array(view.attr("copy")());
  view.attr("flags").attr("writeable") = false;
  return view;
}

py::dict EyesDict(const Twin& twin, bool copy) {
  py::dict d;
  d["left"] = EyeArray(twin.record().left_eye, copy);
  d["right"] = EyeArray(twin.record().right_eye, copy);
  return d;
}

// every stepped tick's signals: name -> float64 column
py::dict TraceDict(const Twin& twin) {
  const auto& names = twin.signal_names();
  const auto& rows = twin.rows();
  const std::size_t n = names.size(), ticks = static_cast<std::size_t>(twin.ticks());
  py::dict columns;
  for (std::size_t c = 0; c < n; ++c) {
    py::array_t<double> column(static_cast<py::ssize_t>(ticks));
    double* out = column.mutable_data();
    for (std::size_t k = 0; k < ticks; ++k) out[k] = rows[k * n + c];
    columns[py::str(names[c])] = column;
  }
  return columns;
}

py::list VerdictList(const std::vector<ExpectationResult>& list) {
  py::list out;
  for (const auto& e : list) {
    out.append(py::make_tuple(e.name, std::string(Name(e.kind)), e.passed,
                              e.time_s ? py::object(py::float_(*e.time_s)) : py::object(py::none()), e.detail));
  }
  return out;
}

py::dict RunDict(const RunResult& r) {
  py::dict d;
  d["out_dir"] = r.out_dir;
  d["ticks"] = r.ticks;
  d["wall_s"] = r.wall_s;
  d["passed"] = r.passed;
  d["ended"] = r.ended();
  d["stop_signal"] = r.stop_signal;
  d["expectations"] = VerdictList(r.expectations);
  d["checks"] = VerdictList(r.checks);
  d["mujoco_warnings"] = r.mujoco_warnings;
  d["video_frames"] = r.video_frames;
  d["gl_renderer"] = r.gl_renderer;
  d["bus"] = r.bus.Describe();
  return d;
}

// InputError -> mexi.InputError (a ValueError) with str "FILE:LINE: what" and .file, .line,
// .message; WriteError -> mexi.WriteError (an OSError)
// leaked on purpose: the types live as long as the interpreter, past static destructors
py::exception<InputError>* input_error = nullptr;
py::exception<WriteError>* write_error = nullptr;

void RegisterErrors(py::module_& m) {
  input_error = new py::exception<InputError>(m, "InputError", PyExc_ValueError);
  write_error = new py::exception<WriteError>(m, "WriteError", PyExc_OSError);
  input_error->doc() = "Bad input (a scenario, a config, a model): str is 'FILE:LINE: what', as the CLI prints it.";
  write_error->doc() = "An output could not be written (a full disk): the CLI's exit code 3.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object error = py::handle(input_error->ptr())(py::str(e.what()));
      error.attr("file") = e.file();
      error.attr("line") = e.line();
      error.attr("message") = e.message();
      PyErr_SetObject(input_error->ptr(), error.ptr());
    } catch (const WriteError& e) {
      py::object error = py::handle(write_error->ptr())(py::str(e.what()));
      error.attr("errno") = e.code().value();
      PyErr_SetObject(write_error->ptr(), error.ptr());
    }
  });
}

void BindTwin(py::module_& m) {
  py::class_<Twin>(m, "Twin", "The closed loop of one scenario, stepped one tick at a time (mexi.Twin wraps it).")
      .def(py::init([](const std::string& scenario, std::optional<std::uint64_t> seed,
                       const std::optional<std::string>& config) {
             py::gil_scoped_release release;  // the scene is built, the model loaded, the GL context made
             return std::make_unique<Twin>(scenario, seed, config.value_or(""));
           }),
           py::arg("scenario"), py::arg("seed") = py::none(), py::arg("config") = py::none(),
           "Loads the scenario and the run config and assembles the rig. Raises InputError on bad input.")
      .def(
          "step",
          [](Twin& twin) {
            {
              py::gil_scoped_release release;  // render, perception, model, physics
              twin.Step();
            }
            return RecordDict(twin);
          },
          "Runs one tick and returns its record as a dict.")
      .def("record", &RecordDict, "The last tick's record as a dict.")
      .def("eyes", &EyesDict, py::arg("copy") = false, "Both eye images: {'left': array, 'right': array}.")
      .def("trace", &TraceDict, "Every stepped tick's signals: {name: float64 array}.")
      .def_property_readonly("done", &Twin::done, "True once every tick of the scenario has run.")
      .def_property_readonly("ticks", &Twin::ticks, "Ticks stepped so far.")
      .def_property_readonly("planned_ticks", &Twin::planned_ticks, "The scenario's duration in ticks.")
      .def_property_readonly("t", &Twin::t, "Simulated seconds so far (ticks * tick_s).")
      .def_property_readonly("tick_s", &Twin::tick_s, "Seconds of simulated time per tick.")
      .def_property_readonly("seed", &Twin::seed, "The seed (the scenario's unless given).")
      .def_property_readonly(
          "scenario_name", [](const Twin& twin) { return twin.scenario().name; }, "The scenario's name.")
      .def_property_readonly("signal_names", &Twin::signal_names, "The signals' names, in trace.csv's column order.");
}

}  // namespace

}  // namespace mexi::python

// at global scope, as pybind11 asks
PYBIND11_MODULE(_mexi, m) {
  using namespace mexi;
  using namespace mexi::python;
  m.doc() = "The MEXI twin's C++ engine (use the package mexi, docs/python.md).";
  spdlog::set_pattern("%^%l%$: %v");  // the log's lines as the CLI writes them (cli/main.cc)
  RegisterErrors(m);
  BindTwin(m);
  m.def(
      "run",
      [](const std::string& scenario, const std::optional<std::string>& out, std::optional<std::uint64_t> seed,
         const std::optional<std::string>& config, bool record) {
        RunCall call{scenario, out.value_or(""), seed, config.value_or(""), record};
        RunResult result;
        {
          py::gil_scoped_release release;
          result = RunLikeCli(call);
        }
        return RunDict(result);
      },
      py::arg("scenario"), py::arg("out") = py::none(), py::arg("seed") = py::none(), py::arg("config") = py::none(),
      py::arg("record") = false, "Runs a scenario as `mexi run --quiet` does; returns the result as a dict.");
  m.def("project_root", &ProjectRoot, "The project root (models/, config/, data/): $MEXI_ROOT, else the source tree.");
}
