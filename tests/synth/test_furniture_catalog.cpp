// Tests of real furniture (furniture_catalog.h): a tiny Sweet Home 3D catalogue written here
// (a stored zip with a properties file, an OBJ cube and its MTL) is read, scaled to its
// catalogued size and placed in scenes deterministically; without a catalogue the scenes are the
// procedural ones. When Debian's sweethome3d-furniture is installed, its models are read too.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "synth/furniture_catalog.h"
#include "synth/scene_family.h"
#include "synth/scene_renderer.h"
#include "synth/zip_archive.h"
#include "synth_test_util.h"

namespace df::synth {
namespace {
namespace fs = std::filesystem;

std::uint32_t crc32(const std::string& s) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char ch : s) {
    c ^= ch;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

void le(std::string& out, std::uint32_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFF);
}

/// A zip of uncompressed ("stored") members.
void write_zip(const std::string& path, const std::vector<std::pair<std::string, std::string>>& members) {
  std::string out, dir;
  for (const auto& [name, data] : members) {
    const std::uint32_t offset = static_cast<std::uint32_t>(out.size()), crc = crc32(data);
    const std::uint32_t n = static_cast<std::uint32_t>(data.size());
    le(out, 0x04034b50, 4), le(out, 20, 2), le(out, 0, 2), le(out, 0, 2), le(out, 0, 2), le(out, 0, 2);
    le(out, crc, 4), le(out, n, 4), le(out, n, 4), le(out, static_cast<std::uint32_t>(name.size()), 2), le(out, 0, 2);
    out += name + data;
    le(dir, 0x02014b50, 4), le(dir, 20, 2), le(dir, 20, 2), le(dir, 0, 2), le(dir, 0, 2), le(dir, 0, 2), le(dir, 0, 2);
    le(dir, crc, 4), le(dir, n, 4), le(dir, n, 4), le(dir, static_cast<std::uint32_t>(name.size()), 2);
    le(dir, 0, 2), le(dir, 0, 2), le(dir, 0, 2), le(dir, 0, 2), le(dir, 0, 4), le(dir, offset, 4);
    dir += name;
  }
  const std::uint32_t dir_offset = static_cast<std::uint32_t>(out.size());
  out += dir;
  le(out, 0x06054b50, 4), le(out, 0, 2), le(out, 0, 2), le(out, static_cast<std::uint32_t>(members.size()), 2);
  le(out, static_cast<std::uint32_t>(members.size()), 2), le(out, static_cast<std::uint32_t>(dir.size()), 4);
  le(out, dir_offset, 4), le(out, 0, 2);
  std::ofstream(path, std::ios::binary) << out;
}

/// A unit cube from (0,0,0) to (2,1,4) in Sweet Home 3D's frame (y up): 12 triangles, red.
const char* kCubeObj = R"(mtllib cube.mtl
v 0 0 0
v 2 0 0
v 2 1 0
v 0 1 0
v 0 0 4
v 2 0 4
v 2 1 4
v 0 1 4
usemtl red
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 4 8 7
f 4 7 3
f 1 5 8
f 1 8 4
f 2 3 7
f 2 7 6
)";

/// A catalogue of two chairs (50 × 40 × 90 cm) and a small box (20 cm) in `folder`.
void write_catalogue(const std::string& folder) {
  const std::string props =
      "# test catalogue\n"
      "id#1=test#chair\nname#1=Test chair\ncategory#1=Office\ncreator#1=Tester\nmodel#1=/cube/cube.obj\n"
      "width#1=50\ndepth#1=40\nheight#1=90\nmovable#1=true\ndoorOrWindow#1=false\n"
      "id#2=test#chair2\nname#2=Other chair\ncategory#2=Office\ncreator#2=Tester\nmodel#2=/cube/cube.obj\n"
      "width#2=45\ndepth#2=45\nheight#2=85\n"
      "id#3=test#box\nname#3=Tiny box\ncategory#3=Miscellaneous\ncreator#3=Tester\nmodel#3=/cube/cube.obj\n"
      "width#3=10\ndepth#3=10\nheight#3=8\n"
      "id#4=test#door\nname#4=Door\ncategory#4=Doors and windows\nmodel#4=/cube/cube.obj\n"
      "width#4=90\ndepth#4=10\nheight#4=200\ndoorOrWindow#4=true\n";
  write_zip(folder + "/test.sh3f", {{"LICENSE.TXT", "This file is under the Creative Commons Zero license\n"},
                                    {"PluginFurnitureCatalog.properties", props},
                                    {"cube/cube.obj", kCubeObj},
                                    {"cube/cube.mtl", "newmtl red\nKd 1 0 0\n"}});
}

TEST(FurnitureCatalog, ReadsScalesAndOrientsModels) {
  if (!furniture_support_built()) GTEST_SKIP() << "built without minizip/tinyobjloader";
  test::TempDir dir;
  write_catalogue(dir.str());
  const FurnitureCatalog c = FurnitureCatalog::open(dir.str());
  ASSERT_EQ(c.models().size(), 3u);  // the door is left out
  const FurnitureModel& m = c.models()[0];
  EXPECT_EQ(m.kind, FurnitureKind::kChair);
  EXPECT_EQ(c.models()[2].kind, FurnitureKind::kSmall);
  EXPECT_EQ(m.creator, "Tester");
  EXPECT_NE(m.licence.find("Creative Commons Zero"), std::string::npos);
  EXPECT_NEAR(m.size.x(), 0.5, 1e-12);
  EXPECT_NEAR(m.size.z(), 0.9, 1e-12);
  const FurnitureMesh mesh = c.load(0);
  ASSERT_TRUE(mesh.shape);
  EXPECT_EQ(mesh.shape->triangles(), 12u);
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
  for (const auto& v : mesh.shape->vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  // Width along x, depth along y (Sweet Home 3D's z), height along z (its y), base on the floor.
  EXPECT_NEAR(lo.x(), -0.25f, 1e-5f);
  EXPECT_NEAR(hi.x(), 0.25f, 1e-5f);
  EXPECT_NEAR(lo.y(), -0.2f, 1e-5f);
  EXPECT_NEAR(hi.y(), 0.2f, 1e-5f);
  EXPECT_NEAR(lo.z(), 0.0f, 1e-6f);
  EXPECT_NEAR(hi.z(), 0.9f, 1e-5f);
  ASSERT_GE(mesh.materials.size(), 1u);
  EXPECT_NEAR(mesh.materials[0].diffuse.x(), 1.0f, 1e-6f);
  EXPECT_NEAR(mesh.materials[0].diffuse.y(), 0.0f, 1e-6f);
}

TEST(FurnitureCatalog, FurnishesScenesDeterministicallyAndRendersThem) {
  if (!furniture_support_built()) GTEST_SKIP() << "built without minizip/tinyobjloader";
  test::TempDir dir;
  write_catalogue(dir.str());
  SynthOptions o = test::quick_options();
  o.scene.furniture_folder = dir.str();
  o.scene.furniture_probability = 1.0;
  const Scene a = build_scene(SceneFamily::kOffice, 3, o.scene);
  const Scene b = build_scene(SceneFamily::kOffice, 3, o.scene);
  ASSERT_FALSE(a.meshes.empty());  // the office's chairs are the catalogue's
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (std::size_t i = 0; i < a.meshes.size(); ++i)
    EXPECT_TRUE(a.meshes[i].pose.matrix().isApprox(b.meshes[i].pose.matrix(), 0.0));
  EXPECT_NE(a.meshes[0].source.find("Tester"), std::string::npos);
  // Rendered: the mesh triangles are in the geometry and the view has depth.
  const SceneRenderer r(a, o);
  std::size_t scene_triangles = 0;
  for (const MeshObject& m : a.meshes) scene_triangles += m.shape->triangles();
  EXPECT_GE(r.geometry().triangles.size(), scene_triangles);
  const CameraTarget& t = a.targets[static_cast<std::size_t>(a.focus)];
  const Eigen::Vector3d eye = t.point + Eigen::Vector3d(0.3, -t.distance, 0.4);
  Eigen::Matrix3d R;  // look at the target, z forward, y down
  const Eigen::Vector3d z = (t.point - eye).normalized(), x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  R << x, z.cross(x), z;
  PinholeCamera cam;
  cam.width = 64, cam.height = 48, cam.fx = cam.fy = 52, cam.cx = 31.5, cam.cy = 23.5;
  const RenderedView v = r.render(cam, SE3d(SO3d::from_matrix(R), eye), 2);
  int valid = 0;
  for (std::size_t k = 0; k < v.depth.size(); ++k) valid += v.depth.data()[k] > 0;
  EXPECT_GT(valid, 64 * 48 / 2);
}

TEST(FurnitureCatalog, WithoutACatalogueScenesStayProcedural) {
  test::TempDir dir;  // an empty folder: no catalogues
  SynthOptions o = test::quick_options();
  const Scene plain = build_scene(SceneFamily::kLivingRoom, 5, o.scene);
  o.scene.furniture_folder = dir.str();
  const Scene empty = build_scene(SceneFamily::kLivingRoom, 5, o.scene);
  EXPECT_TRUE(plain.meshes.empty());
  EXPECT_TRUE(empty.meshes.empty());
  // Exactly the same scene: no draw depends on the (absent) catalogue.
  EXPECT_EQ(plain.object_count(), empty.object_count());
  ASSERT_EQ(plain.boxes.size(), empty.boxes.size());
  for (std::size_t i = 0; i < plain.boxes.size(); ++i)
    EXPECT_TRUE(plain.boxes[i].pose.matrix().isApprox(empty.boxes[i].pose.matrix(), 0.0));
  o.scene.furniture_folder = (fs::path(dir.str()) / "missing").string();
  EXPECT_THROW(build_scene(SceneFamily::kOffice, 1, o.scene), InputError);
}

TEST(FurnitureCatalog, DebianPackageModelsLoad) {
  if (!furniture_support_built()) GTEST_SKIP() << "built without minizip/tinyobjloader";
  if (!fs::is_directory(FurnitureCatalog::kAutoFolder))
    GTEST_SKIP() << "sweethome3d-furniture is not installed (" << FurnitureCatalog::kAutoFolder << ")";
  const FurnitureCatalog c = FurnitureCatalog::open("auto");
  EXPECT_GT(c.models().size(), 300u);
  for (FurnitureKind k : {FurnitureKind::kChair, FurnitureKind::kTable, FurnitureKind::kSofa, FurnitureKind::kShelf,
                          FurnitureKind::kBed, FurnitureKind::kLamp, FurnitureKind::kSmall}) {
    const std::vector<int> of = c.of_kind(k);
    ASSERT_FALSE(of.empty()) << to_string(k);
    const FurnitureMesh m = c.load(of.front());
    ASSERT_TRUE(m.shape) << c.models()[static_cast<std::size_t>(of.front())].name;
    EXPECT_GT(m.shape->triangles(), 0u);
  }
}

}  // namespace
}  // namespace df::synth
