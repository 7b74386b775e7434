// RenderMap in-process: a LuxboundServer on 127.0.0.1:0, a small finished job, its maps
// decoded back with OpenImageIO, and the refusals with their codes and field names.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <string>

// Protobuf's headers before OpenImageIO's: its farmhash.h undefines glibc's bswap_32 macros.
#include "server/api/demo_scene.h"
// clang-format off
#include "render/decode_image.h"
// clang-format on
#include "server/service/logging.h"
#include "server/service/luxbound_server.h"
#include "service/grpc_test_client.h"
#include "service/temp_dir.h"
#include "service/test_scenes.h"

namespace luxbound::service {
namespace {

using luxbound::render::testing::decode_image;
using luxbound::v1::Job;
using luxbound::v1::RenderMapChunk;
using luxbound::v1::RenderMapRequest;
using ::testing::HasSubstr;

struct Map {
  grpc::Status status;
  std::string content_type;
  int width = 0, height = 0, chunks = 0;
  std::string bytes;
};

class RenderMapRpcTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { configure_logging("warn", LogFormat::kText).IgnoreError(); }

  void SetUp() override {
    ServerOptions options;
    options.listen = "127.0.0.1:0";
    options.data_dir = (dir_.path() / "data").string();
    options.shutdown_grace = absl::ZeroDuration();
    absl::StatusOr<std::unique_ptr<LuxboundServer>> server = LuxboundServer::start(options);
    ASSERT_TRUE(server.ok()) << server.status();
    server_ = *std::move(server);
    stub_ = testing::make_stub(server_->address());
  }

  std::string finished_tiny_job() {
    Job job;
    const grpc::Status s =
        testing::submit(*stub_, testing::tiny_scene(), testing::loose_targets(), &job);
    EXPECT_TRUE(s.ok()) << s.error_message();
    EXPECT_EQ(testing::watch(*stub_, job.name()).events.back().state(), Job::SUCCEEDED);
    return job.name();
  }

  Map render(const RenderMapRequest& request) {
    grpc::ClientContext context;
    context.set_deadline(testing::in_seconds(60));
    auto reader = stub_->RenderMap(&context, request);
    Map map;
    RenderMapChunk chunk;
    while (reader->Read(&chunk)) {
      if (map.chunks++ == 0) {
        map.content_type = chunk.content_type();
        map.width = chunk.width();
        map.height = chunk.height();
      }
      EXPECT_LE(chunk.data().size(), size_t{1} << 20);
      map.bytes += chunk.data();
    }
    map.status = reader->Finish();
    return map;
  }

  static RenderMapRequest grid_request(const std::string& name, luxbound::v1::MapFormat format) {
    RenderMapRequest request;
    request.set_name(name);
    request.mutable_view()->set_grid_id("g");
    request.mutable_view()->set_width_px(64);
    request.set_format(format);
    return request;
  }

  testing::TempDir dir_;
  std::unique_ptr<LuxboundServer> server_;
  std::unique_ptr<testing::Stub> stub_;
};

TEST_F(RenderMapRpcTest, PngAndExrOfAFinishedJobDecodeWithTheRequestedSize) {
  const std::string name = finished_tiny_job();

  RenderMapRequest png_request = grid_request(name, luxbound::v1::MAP_FORMAT_PNG);
  png_request.mutable_isolux()->set_mode(luxbound::v1::MapIsolux::AUTOMATIC);
  const Map png = render(png_request);
  ASSERT_TRUE(png.status.ok()) << png.status.error_message();
  EXPECT_EQ(png.content_type, "image/png");
  const auto png_image = decode_image(png.bytes, "x.png");
  EXPECT_EQ(png_image.spec.width, png.width);
  EXPECT_EQ(png_image.spec.height, png.height);
  EXPECT_GE(png.width, 64);  // the map plus its legend
  EXPECT_EQ(png_image.spec.nchannels, 3);

  const Map exr = render(grid_request(name, luxbound::v1::MAP_FORMAT_EXR));
  ASSERT_TRUE(exr.status.ok()) << exr.status.error_message();
  EXPECT_EQ(exr.content_type, "image/x-exr");
  const auto exr_image = decode_image(exr.bytes, "x.exr");
  EXPECT_EQ(exr_image.spec.width, 64);  // a square grid: 64 x 64, exactly the map
  EXPECT_EQ(exr_image.spec.height, 64);
  EXPECT_EQ(exr.width, 64);
  EXPECT_EQ(exr.height, 64);

  // A camera view and a surface plan view draw the stored leaf elements.
  RenderMapRequest camera;
  camera.set_name(name);
  camera.set_format(luxbound::v1::MAP_FORMAT_EXR);
  luxbound::v1::CameraView* c = camera.mutable_view()->mutable_camera();
  testing::set_vec3(1, -1, 1.5, c->mutable_position());
  testing::set_vec3(1, 1, 0, c->mutable_look_at());
  c->set_width_px(80);
  c->set_height_px(60);
  const Map camera_map = render(camera);
  ASSERT_TRUE(camera_map.status.ok()) << camera_map.status.error_message();
  const auto camera_image = decode_image(camera_map.bytes, "x.exr");
  EXPECT_EQ(camera_image.spec.width, 80);
  EXPECT_EQ(camera_image.spec.height, 60);

  RenderMapRequest floor = grid_request(name, luxbound::v1::MAP_FORMAT_PNG);
  floor.mutable_view()->set_surface_id("floor");
  const Map floor_map = render(floor);
  EXPECT_TRUE(floor_map.status.ok()) << floor_map.status.error_message();
}

TEST_F(RenderMapRpcTest, BadRequestsNameTheField) {
  const std::string name = finished_tiny_job();

  RenderMapRequest unknown_grid = grid_request(name, luxbound::v1::MAP_FORMAT_PNG);
  unknown_grid.mutable_view()->set_grid_id("nope");
  const Map grid = render(unknown_grid);
  EXPECT_EQ(grid.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  const google::rpc::BadRequest grid_bad = testing::bad_request_of(grid.status);
  ASSERT_EQ(grid_bad.field_violations_size(), 1);
  EXPECT_EQ(grid_bad.field_violations(0).field(), "view.grid_id");

  RenderMapRequest zero = grid_request(name, luxbound::v1::MAP_FORMAT_PNG);
  zero.mutable_view()->set_width_px(0);
  const Map zero_map = render(zero);
  EXPECT_EQ(zero_map.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  ASSERT_EQ(testing::bad_request_of(zero_map.status).field_violations_size(), 1);
  EXPECT_EQ(testing::bad_request_of(zero_map.status).field_violations(0).field(), "view.width_px");

  // A huge image is refused at once, not attempted.
  RenderMapRequest huge;
  huge.set_name(name);
  luxbound::v1::CameraView* c = huge.mutable_view()->mutable_camera();
  testing::set_vec3(1, -1, 1.5, c->mutable_position());
  testing::set_vec3(1, 1, 0, c->mutable_look_at());
  c->set_width_px(8192);
  c->set_height_px(8192);
  const auto start = std::chrono::steady_clock::now();
  const Map huge_map = render(huge);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  EXPECT_EQ(huge_map.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(testing::bad_request_of(huge_map.status).field_violations(0).field(), "view.camera");
  EXPECT_THAT(huge_map.status.error_message(), HasSubstr("over the limit"));

  RenderMapRequest unknown_job =
      grid_request("jobs/0123456789abcdef", luxbound::v1::MAP_FORMAT_PNG);
  EXPECT_EQ(render(unknown_job).status.error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST_F(RenderMapRpcTest, AnUnfinishedJobIsAFailedPrecondition) {
  Job slow;
  ASSERT_TRUE(
      testing::submit(*stub_, api::demo_office_scene(), testing::slow_targets(30), &slow).ok());
  const Map map = render(grid_request(slow.name(), luxbound::v1::MAP_FORMAT_PNG));
  EXPECT_EQ(map.status.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_THAT(map.status.error_message(), HasSubstr("SUCCEEDED"));
}

}  // namespace
}  // namespace luxbound::service
