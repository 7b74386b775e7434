#include "client/map_command.h"

#include <grpcpp/client_context.h>

#include <chrono>
#include <string>
#include <vector>

#include "CLI/CLI.hpp"
#include "absl/strings/ascii.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "client/exit_codes.h"
#include "client/text_file.h"
#include "luxbound/v1/service.grpc.pb.h"

namespace luxbound::client {
namespace {

absl::Status bad(absl::string_view flag, absl::string_view why) {
  return absl::InvalidArgumentError(absl::StrCat(flag, ": ", why));
}

// "X,Y,Z" in m.
absl::StatusOr<v1::Vec3> parse_vec3(absl::string_view text) {
  const std::vector<absl::string_view> parts = absl::StrSplit(text, ',');
  double xyz[3];
  if (parts.size() != 3) return bad("--camera", absl::StrCat("\"", text, "\" is not X,Y,Z"));
  for (int i = 0; i < 3; ++i) {
    if (!absl::SimpleAtod(parts[i], &xyz[i])) {
      return bad("--camera", absl::StrCat("\"", parts[i], "\" is not a number"));
    }
  }
  v1::Vec3 v;
  v.set_x(xyz[0]);
  v.set_y(xyz[1]);
  v.set_z(xyz[2]);
  return v;
}

absl::Status fill_camera(const MapCommandOptions& o, v1::CameraView* camera) {
  const std::vector<absl::string_view> points = absl::StrSplit(o.camera, ':');
  if (points.size() != 2 && points.size() != 3) {
    return bad("--camera", "give X,Y,Z:LX,LY,LZ[:UX,UY,UZ] (position, look-at, up)");
  }
  absl::StatusOr<v1::Vec3> position = parse_vec3(points[0]);
  if (!position.ok()) return position.status();
  absl::StatusOr<v1::Vec3> look_at = parse_vec3(points[1]);
  if (!look_at.ok()) return look_at.status();
  *camera->mutable_position() = *position;
  *camera->mutable_look_at() = *look_at;
  if (points.size() == 3) {
    absl::StatusOr<v1::Vec3> up = parse_vec3(points[2]);
    if (!up.ok()) return up.status();
    *camera->mutable_up() = *up;
  }
  camera->set_vertical_fov_deg(o.fov_deg);
  const std::vector<absl::string_view> size = absl::StrSplit(o.size, 'x');
  int w = 0, h = 0;
  if (size.size() != 2 || !absl::SimpleAtoi(size[0], &w) || !absl::SimpleAtoi(size[1], &h)) {
    return bad("--size", absl::StrCat("\"", o.size, "\" is not WxH, e.g. 1200x800"));
  }
  camera->set_width_px(w);
  camera->set_height_px(h);
  return absl::OkStatus();
}

absl::Status fill_view(const MapCommandOptions& o, v1::MapView* view) {
  const int given = !o.surface.empty() + !o.grid.empty() + !o.camera.empty();
  if (given != 1) return bad("--surface/--grid/--camera", "give exactly one");
  if (!o.camera.empty()) {
    if (o.width_px || o.pixel_size_m) {
      return bad(o.width_px ? "--width-px" : "--pixel-size", "is for plan views; use --size");
    }
    return fill_camera(o, view->mutable_camera());
  }
  if (!o.surface.empty()) view->set_surface_id(o.surface);
  if (!o.grid.empty()) view->set_grid_id(o.grid);
  if (o.width_px && o.pixel_size_m) return bad("--width-px", "give --pixel-size or this, not both");
  if (o.pixel_size_m) {
    view->set_pixel_size_m(*o.pixel_size_m);
  } else {
    view->set_width_px(o.width_px.value_or(kDefaultMapWidthPx));
  }
  return absl::OkStatus();
}

absl::Status fill_isolux(const std::string& text, v1::MapIsolux* isolux) {
  if (text == "none") {
    isolux->set_mode(v1::MapIsolux::NONE);
    return absl::OkStatus();
  }
  if (text == "auto") {
    isolux->set_mode(v1::MapIsolux::AUTOMATIC);
    return absl::OkStatus();
  }
  isolux->set_mode(v1::MapIsolux::LEVELS);
  for (absl::string_view level : absl::StrSplit(text, ',')) {
    double v = 0;
    if (!absl::SimpleAtod(level, &v)) {
      return bad("--isolux", absl::StrCat("\"", level, "\" is not auto, none or a number"));
    }
    isolux->add_levels(v);
  }
  return absl::OkStatus();
}

absl::StatusOr<v1::MapFormat> format_of(const MapCommandOptions& o) {
  std::string format = absl::AsciiStrToLower(o.format);
  if (format.empty()) {
    const size_t dot = o.out.rfind('.');
    format = dot == std::string::npos ? "" : absl::AsciiStrToLower(o.out.substr(dot + 1));
  }
  if (format == "png") return v1::MAP_FORMAT_PNG;
  if (format == "exr") return v1::MAP_FORMAT_EXR;
  return bad(o.format.empty() ? "--out" : "--format",
             "the format is png or exr (from --format or the extension of --out)");
}

v1::MapQuantity quantity_of(const std::string& name) {
  if (name == "lower") return v1::MAP_QUANTITY_LOWER;
  if (name == "upper") return v1::MAP_QUANTITY_UPPER;
  if (name == "width") return v1::MAP_QUANTITY_WIDTH_ABS;
  if (name == "relative-width") return v1::MAP_QUANTITY_WIDTH_REL;
  return v1::MAP_QUANTITY_ESTIMATE;
}

}  // namespace

CLI::App* add_map_subcommand(CLI::App& app, MapCommandOptions& options) {
  CLI::App* map = app.add_subcommand(
      "map",
      "Draw an illuminance map of a SUCCEEDED job: a plan view of a surface or grid, or a "
      "camera view, as PNG (legend, isolux lines) or EXR (lower, upper, estimate in lux).");
  map->add_option("JOB", options.job, "the job name, jobs/{id}")->required();
  CLI::Option* surface =
      map->add_option("--surface", options.surface, "plan view of this surface id")
          ->type_name("ID");
  CLI::Option* grid =
      map->add_option("--grid", options.grid, "plan view of this grid id")->type_name("ID");
  CLI::Option* camera = map->add_option("--camera", options.camera,
                                        "camera view: position:look-at[:up], m "
                                        "(up defaults to 0,0,1)")
                            ->type_name("X,Y,Z:LX,LY,LZ[:UX,UY,UZ]");
  surface->excludes(grid)->excludes(camera);
  grid->excludes(camera);
  map->add_option("--fov", options.fov_deg, "camera: vertical field of view, degrees, 1-170")
      ->type_name("DEG")
      ->capture_default_str();
  map->add_option("--size", options.size, "camera: image size, px")
      ->type_name("WxH")
      ->capture_default_str();
  map->add_option("--quantity", options.quantity, "what to show (lux; relative-width unitless)")
      ->check(CLI::IsMember({"lower", "upper", "estimate", "width", "relative-width"}))
      ->capture_default_str();
  map->add_option("--scale", options.scale, "colour map")
      ->check(CLI::IsMember({"viridis", "turbo"}))
      ->capture_default_str();
  map->add_flag("--log", options.log, "logarithmic colour scale");
  map->add_option_function<double>(
         "--min", [&options](const double& v) { options.min = v; },
         "fixed low end of the scale (default: the data's)")
      ->type_name("V");
  map->add_option_function<double>(
         "--max", [&options](const double& v) { options.max = v; },
         "fixed high end of the scale (default: the data's)")
      ->type_name("V");
  map->add_option("--isolux", options.isolux, "isolux lines on plan views: auto, none or levels")
      ->type_name("auto|none|V,V,...")
      ->capture_default_str();
  CLI::Option* width = map->add_option_function<int>(
                              "--width-px", [&options](const int& v) { options.width_px = v; },
                              "plan views: map width, px (default 1000)")
                           ->type_name("N");
  CLI::Option* pixel =
      map->add_option_function<double>(
             "--pixel-size", [&options](const double& v) { options.pixel_size_m = v; },
             "plan views: m per pixel")
          ->type_name("M");
  width->excludes(pixel);
  map->add_option("--format", options.format, "png or exr (default: from the --out extension)")
      ->check(CLI::IsMember({"png", "exr"}));
  map->add_option("--label", options.label, "names the job in the title (default: its name)");
  map->add_option("--out", options.out, "the file to write")->type_name("FILE")->required();
  add_server_flag(*map, options.service);
  return map;
}

absl::StatusOr<v1::RenderMapRequest> make_map_request(const MapCommandOptions& o) {
  v1::RenderMapRequest request;
  request.set_name(o.job);
  if (absl::Status s = fill_view(o, request.mutable_view()); !s.ok()) return s;
  request.set_quantity(quantity_of(o.quantity));
  v1::MapScale* scale = request.mutable_scale();
  scale->set_colour_map(o.scale == "turbo" ? v1::COLOUR_MAP_TURBO : v1::COLOUR_MAP_VIRIDIS);
  scale->set_logarithmic(o.log);
  if (o.min) scale->set_min(*o.min);
  if (o.max) scale->set_max(*o.max);
  if (absl::Status s = fill_isolux(o.isolux, request.mutable_isolux()); !s.ok()) return s;
  absl::StatusOr<v1::MapFormat> format = format_of(o);
  if (!format.ok()) return format.status();
  request.set_format(*format);
  request.set_label(o.label);
  return request;
}

int run_map_command(const MapCommandOptions& options, std::ostream& out, std::ostream& err) {
  absl::StatusOr<v1::RenderMapRequest> request = make_map_request(options);
  if (!request.ok()) {
    err << "luxbound: " << request.status().message() << "\n";
    return kExitInvalidInput;
  }
  const ServiceConnection connection(options.service);
  if (!connection.setup().ok()) return connection.report_setup(err);
  auto stub = v1::LightingAnalysis::NewStub(connection.channel());
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() +
                       std::chrono::duration_cast<std::chrono::system_clock::duration>(
                           std::chrono::duration<double>(kMapDeadlineSeconds)));
  auto reader = stub->RenderMap(&context, *request);
  v1::RenderMapChunk chunk;
  v1::RenderMapChunk first;
  std::string bytes;
  bool have_first = false;
  while (reader->Read(&chunk)) {
    if (!have_first) {
      first = chunk;
      have_first = true;
    }
    bytes += chunk.data();
  }
  if (grpc::Status s = reader->Finish(); !s.ok()) {
    return connection.report(s, "render a map of " + options.job, err);
  }
  if (absl::Status s = write_text_file(options.out, bytes); !s.ok()) {
    err << "luxbound: " << s.message() << "\n";
    return kExitError;
  }
  out << "wrote " << options.out << " (" << first.width() << " x " << first.height() << " px, "
      << first.content_type() << ")\n";
  return kExitOk;
}

}  // namespace luxbound::client
