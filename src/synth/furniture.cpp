#include "synth/furniture.h"

#include <cmath>
#include <vector>

#include "synth/procedural_texture.h"

namespace df::synth {
namespace {
using V2d = Eigen::Vector2d;
using V3d = Eigen::Vector3d;
using V3 = Eigen::Vector3f;
using M3d = Eigen::Matrix3d;

// [m] Wall-mounted things stand this far off the wall so that they never share its plane.
constexpr double kOnWall = 0.006;

M3d lying_along(double yaw) {
  // Cylinder axis (local z) horizontal, along the direction `yaw`.
  return yaw_rotation(yaw) * Eigen::AngleAxisd(M_PI / 2, V3d::UnitY()).toRotationMatrix();
}

/// The rectangle of a box footprint of size (sx, sy) at `centre` turned by `yaw`, axis-aligned.
FloorRect footprint(const V2d& centre, double sx, double sy, double yaw) {
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  const double hx = 0.5 * (c * sx + s * sy), hy = 0.5 * (s * sx + c * sy);
  return {centre.x() - hx, centre.y() - hy, centre.x() + hx, centre.y() + hy};
}

int paper_material(SceneBuilder& b) {
  return b.textured(TextureKind::kPaint, V3(0.75f, 0.74f, 0.7f), V3(0.7f, 0.7f, 0.68f), 0.002f);
}
}  // namespace

V3d Surface::world(double lx, double ly, double lz) const { return centre + yaw_rotation(yaw) * V3d(lx, ly, lz); }

void add_room_shell(SceneBuilder& b, const RoomFrame& room, const RoomMaterials& m) {
  const double L = room.length, W = room.width, H = room.height;
  b.quad(V3d(L / 2, W / 2, 0), M3d::Identity(), V2d(L, W), m.floor);
  b.quad(V3d(L / 2, W / 2, H), Eigen::AngleAxisd(M_PI, V3d::UnitX()).toRotationMatrix(), V2d(L, W), m.ceiling);
  for (int w = 0; w < 4; ++w) {
    const double len = room.wall_length(w);
    b.quad(room.on_wall(w, len / 2, H / 2), room.wall_rotation(w), V2d(len, H), m.wall);
    const double sh = b.rng().uniform(0.06, 0.1), sd = 0.015;
    b.box(room.on_wall(w, len / 2, sh / 2, sd / 2), V3d(len, sd, sh), room.furniture_rotation(w), m.skirting, false);
  }
}

void add_ceiling_lamp(SceneBuilder& b, const RoomFrame& room, double x, double y, const V2d& size, const V3& radiance) {
  const M3d down = Eigen::AngleAxisd(M_PI, V3d::UnitX()).toRotationMatrix();
  const double H = room.height;
  // A shallow housing, the glowing panel just under it, and the light a little below that.
  b.box(V3d(x, y, H - 0.02), V3d(size.x() + 0.04, size.y() + 0.04, 0.04), 0.0, b.flat(V3(0.7f, 0.7f, 0.7f)), true);
  b.quad(V3d(x, y, H - 0.041), down, size, b.emissive(radiance));
  b.light(V3d(x, y, H - 0.045), down, size, radiance);
}

void add_window(SceneBuilder& b, const RoomFrame& room, int wall, double s, double z, double width, double height,
                float daylight) {
  Rng& rng = b.rng();
  // The view: a bright photo-like poster shown as emitted light.
  const int view = b.one_off(TextureKind::kPoster, V3(0.7f, 0.8f, 0.9f), V3(0.3f, 0.4f, 0.3f), 0, 0, daylight * 0.6f);
  b.quad(room.on_wall(wall, s, z, 0.002), room.wall_rotation(wall), V2d(width, height), view);
  const int frame = b.flat(rng.chance(0.7) ? b.neutral(0.7, 0.85) : b.wood_colour());
  const M3d R = room.furniture_rotation(wall);
  const double t = 0.05, d = 0.06;
  b.box(room.on_wall(wall, s, z + height / 2, d / 2), V3d(width + 2 * t, d, t), R, frame);
  b.box(room.on_wall(wall, s, z - height / 2, d / 2), V3d(width + 2 * t, d, t), R, frame);
  b.box(room.on_wall(wall, s - width / 2, z, d / 2), V3d(t, d, height), R, frame);
  b.box(room.on_wall(wall, s + width / 2, z, d / 2), V3d(t, d, height), R, frame);
  b.box(room.on_wall(wall, s, z, d / 2), V3d(0.03, d * 0.8, height), R, frame);  // mullion
  if (rng.chance(0.6)) b.box(room.on_wall(wall, s, z, d / 2), V3d(width, d * 0.8, 0.03), R, frame);
  b.box(room.on_wall(wall, s, z - height / 2 - t / 2 - 0.015, 0.1), V3d(width + 0.2, 0.2, 0.03), R, frame);  // sill
  // Daylight enters through the opening, facing into the room.
  b.light(room.on_wall(wall, s, z, 0.07), room.wall_rotation(wall), V2d(width, height), V3(0.9f, 0.95f, 1.05f) * daylight);
}

void add_door(SceneBuilder& b, const RoomFrame& room, int wall, double s, int material) {
  const M3d R = room.furniture_rotation(wall);
  const double w = 0.9, h = 2.05;
  b.box(room.on_wall(wall, s, h / 2, 0.02), V3d(w, 0.04, h), R, material, false);
  const int frame = b.flat(b.neutral(0.6, 0.8));
  b.box(room.on_wall(wall, s - w / 2 - 0.03, h / 2 + 0.015, 0.025), V3d(0.06, 0.05, h + 0.03), R, frame, false);
  b.box(room.on_wall(wall, s + w / 2 + 0.03, h / 2 + 0.015, 0.025), V3d(0.06, 0.05, h + 0.03), R, frame, false);
  b.box(room.on_wall(wall, s, h + 0.03, 0.025), V3d(w + 0.12, 0.05, 0.06), R, frame);
  const int metal = b.flat(V3(0.55f, 0.55f, 0.52f));
  const double side = b.rng().chance(0.5) ? 1 : -1;
  const V3d knob = room.on_wall(wall, s + side * (w / 2 - 0.08), 1.0, 0.04);
  b.cylinder(knob, 0.025, 0.015, metal, room.wall_rotation(wall));
  b.box(knob + room.normal(wall) * 0.05 - room.tangent(wall) * side * 0.05, V3d(0.12, 0.02, 0.02), R, metal);
}

int add_picture(SceneBuilder& b, const RoomFrame& room, int wall, double s, double z, double width, double height,
                bool framed) {
  const int tw = 512, th = std::abs(height - width) < 0.15 * width ? 512 : (height > width ? 1024 : 256);
  const int poster = b.one_off(TextureKind::kPoster, b.object_colour(), b.object_colour(), tw, th);
  b.quad(room.on_wall(wall, s, z, framed ? 0.012 : kOnWall), room.wall_rotation(wall), V2d(width, height), poster);
  if (framed) {
    const int frame = b.flat(b.rng().chance(0.5) ? b.neutral(0.03, 0.1) : b.wood_colour());
    const M3d R = room.furniture_rotation(wall);
    const double t = 0.03, d = 0.025;
    b.box(room.on_wall(wall, s, z + height / 2 + t / 2, d / 2), V3d(width + 2 * t, d, t), R, frame, true);
    b.box(room.on_wall(wall, s, z - height / 2 - t / 2, d / 2), V3d(width + 2 * t, d, t), R, frame, true);
    b.box(room.on_wall(wall, s - width / 2 - t / 2, z, d / 2), V3d(t, d, height), R, frame, true);
    b.box(room.on_wall(wall, s + width / 2 + t / 2, z, d / 2), V3d(t, d, height), R, frame, true);
  }
  return poster;
}

Surface add_table(SceneBuilder& b, const V2d& c, double yaw, const V3d& size, int top_material, int leg_material,
                  bool panel_legs) {
  {
    const V3d lo(size.x() * 0.6, size.y() * 0.6, size.z() - 0.15), hi(size.x() * 1.1, size.y() * 1.1, size.z() + 0.1);
    int m = b.pick_model(panel_legs ? FurnitureKind::kDesk : FurnitureKind::kTable, hi, lo);
    if (m < 0 && panel_legs) m = b.pick_model(FurnitureKind::kTable, hi, lo);
    if (m >= 0 && b.place_model(m, V3d(c.x(), c.y(), 0), yaw_rotation(yaw))) {
      const FurnitureModel& f = b.model(m);
      b.occupy(footprint(c, f.size.x(), f.size.y(), yaw));
      const double top = f.drop_on_top > 0.3 ? f.drop_on_top : f.size.z();
      return {V3d(c.x(), c.y(), top), V2d(f.size.x() * 0.85, f.size.y() * 0.85), yaw};
    }
  }
  const double top_t = b.rng().uniform(0.025, 0.045), h = size.z();
  b.box(V3d(c.x(), c.y(), h - top_t / 2), V3d(size.x(), size.y(), top_t), yaw, top_material);
  const M3d R = yaw_rotation(yaw);
  const double leg_h = h - top_t;
  if (panel_legs) {
    for (double sx : {-1.0, 1.0}) {
      const V3d p = V3d(c.x(), c.y(), 0) + R * V3d(sx * (size.x() / 2 - 0.03), 0, leg_h / 2);
      b.box(p, V3d(0.03, size.y() - 0.06, leg_h), yaw, leg_material, false);
    }
    b.box(V3d(c.x(), c.y(), 0) + R * V3d(0, -size.y() / 2 + 0.1, leg_h * 0.6), V3d(size.x() - 0.1, 0.02, leg_h * 0.5),
          yaw, leg_material);  // modesty panel
  } else {
    const bool round = b.rng().chance(0.4);
    const double leg = b.rng().uniform(0.035, 0.06);
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) {
        const V3d p = V3d(c.x(), c.y(), 0) + R * V3d(sx * (size.x() / 2 - leg), sy * (size.y() / 2 - leg), 0);
        if (round) b.cylinder(p, leg / 2, leg_h, leg_material).bottom_cap = false;
        else b.box(p + V3d(0, 0, leg_h / 2), V3d(leg, leg, leg_h), yaw, leg_material, false);
      }
  }
  b.occupy(footprint(c, size.x(), size.y(), yaw));
  return {V3d(c.x(), c.y(), h), V2d(size.x(), size.y()), yaw};
}

void add_chair(SceneBuilder& b, const V2d& c, double yaw, int seat_material, int frame_material) {
  if (const int m = b.pick_model(FurnitureKind::kChair, V3d(0.62, 0.66, 1.25), V3d(0.3, 0.3, 0.6));
      m >= 0 && b.place_model(m, V3d(c.x(), c.y(), 0), yaw_rotation(yaw))) {
    b.occupy(footprint(c, 0.6, 0.6, yaw));
    return;
  }
  const M3d R = yaw_rotation(yaw);
  const double w = b.rng().uniform(0.42, 0.5), seat_h = b.rng().uniform(0.44, 0.5);
  const V3d base(c.x(), c.y(), 0);
  b.box(base + V3d(0, 0, seat_h), V3d(w, w, 0.07), yaw, seat_material);
  b.box(base + R * V3d(0, -w / 2 + 0.04, seat_h + 0.3), V3d(w, 0.06, 0.45), yaw, seat_material);  // back, at −y
  if (b.rng().chance(0.5)) {  // office chair: column and star base
    b.cylinder(base + V3d(0, 0, 0.08), 0.025, seat_h - 0.1, frame_material).bottom_cap = false;
    for (int k = 0; k < 5; ++k) {
      const double a = yaw + 2 * M_PI * k / 5;
      b.box(base + V3d(0.16 * std::cos(a), 0.16 * std::sin(a), 0.06), V3d(0.32, 0.04, 0.03), a, frame_material);
      b.sphere(base + V3d(0.3 * std::cos(a), 0.3 * std::sin(a), 0.025), 0.025, frame_material);
    }
  } else {
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0})
        b.box(base + R * V3d(sx * (w / 2 - 0.025), sy * (w / 2 - 0.025), (seat_h - 0.035) / 2),
              V3d(0.03, 0.03, seat_h - 0.035), yaw, frame_material, false);
  }
  b.occupy(footprint(c, 0.6, 0.6, yaw));
}

V3d add_bookcase(SceneBuilder& b, const RoomFrame& room, int wall, double s, double width, double height, int wood) {
  Rng& rng = b.rng();
  const M3d R = room.furniture_rotation(wall);
  const bool along_wall_x = std::abs(room.tangent(wall).x()) > 0.5;
  if (const int m = b.pick_model(FurnitureKind::kShelf, V3d(width * 1.1, 0.55, std::max(height + 0.2, 1.0)),
                                 V3d(width * 0.45, 0.15, 0.7));
      m >= 0) {
    const FurnitureModel& f = b.model(m);
    const double h = f.size.z(), d = f.size.y();
    if (b.place_model(m, room.on_wall(wall, s, f.elevation, d / 2 + 0.01), R)) {
      const V2d c = room.on_wall(wall, s, 0, d / 2).head<2>();
      b.occupy(footprint(c, along_wall_x ? f.size.x() : d, along_wall_x ? d : f.size.x(), 0).grown(0.05));
      return room.on_wall(wall, s, f.elevation + h / 2, d);
    }
  }
  const double depth = rng.uniform(0.28, 0.4), t = 0.02;
  auto at = [&](double along, double z, double out) { return room.on_wall(wall, s + along, z, out); };
  b.box(at(-width / 2 + t / 2, height / 2, depth / 2), V3d(t, depth, height), R, wood, false);
  b.box(at(width / 2 - t / 2, height / 2, depth / 2), V3d(t, depth, height), R, wood, false);
  b.box(at(0, height - t / 2, depth / 2), V3d(width, depth, t), R, wood);
  b.box(at(0, 0.04, depth / 2), V3d(width - 2 * t, depth, 0.08), R, wood, false);
  b.box(at(0, height / 2, 0.005), V3d(width - 2 * t, 0.01, height), R, wood, false);
  const int shelves = std::max(2, static_cast<int>((height - 0.1) / rng.uniform(0.3, 0.4)));
  const double spacing = (height - 0.08 - t) / shelves;
  const int book_back = b.flat(V3(0.05f, 0.04f, 0.035f));
  for (int k = 0; k < shelves; ++k) {
    const double z0 = 0.08 + k * spacing;  // top of this shelf board
    if (k > 0) b.box(at(0, z0 - t / 2, depth / 2), V3d(width - 2 * t, depth - 0.01, t), R, wood);
    double x = -width / 2 + t + 0.01;
    const double end = width / 2 - t - 0.01;
    while (x < end - 0.05) {
      const double room_left = end - x;
      const int kind = rng.pick_weighted({6, 1.5, 1, 1, 1.5});
      if (kind == 0) {  // a row of books: one box whose front shows the spines
        const double w = std::min(room_left, rng.uniform(0.15, 0.6)), h = spacing * rng.uniform(0.65, 0.9);
        const double d = depth * rng.uniform(0.7, 0.9);
        Box& row = b.box(at(x + w / 2, z0 + h / 2, d / 2 + 0.01), V3d(w, d, h), R, book_back, false);
        row.face_material[kPosY] = b.one_off(TextureKind::kBooks, V3(0.5f, 0.3f, 0.2f), V3(0.04f, 0.03f, 0.03f),
                                             w > 0.3 ? 512 : 256, 128);
        row.face_material[kPosZ] = paper_material(b);
        x += w + rng.uniform(0.0, 0.04);
      } else if (kind == 1) {  // a box or file holder
        const double w = std::min(room_left, rng.uniform(0.1, 0.3)), h = spacing * rng.uniform(0.4, 0.85);
        const int m = rng.chance(0.5) ? b.surface(TextureKind::kConcrete, V3(0.45f, 0.32f, 0.2f), V3(0.35f, 0.25f, 0.15f), 0.002f)
                                      : b.flat(b.object_colour());
        Box& bx = b.box(at(x + w / 2, z0 + h / 2, depth / 2), V3d(w, depth * 0.8, h), R, m, false);
        if (rng.chance(0.5)) bx.face_material[kPosY] = b.one_off(TextureKind::kPoster, V3::Ones(), V3::Ones(), 256, 256);
        x += w + 0.02;
      } else if (kind == 2) {  // a vase
        const double r = std::min(room_left / 2, rng.uniform(0.04, 0.08));
        b.cylinder(at(x + r, z0, depth / 2), r, std::min(spacing * 0.8, rng.uniform(0.12, 0.3)), b.flat(b.object_colour()));
        x += 2 * r + 0.03;
      } else if (kind == 3) {  // a ball or ornament
        const double r = std::min({room_left / 2, spacing * 0.4, rng.uniform(0.04, 0.09)});
        b.sphere(at(x + r, z0 + r, depth / 2), r, b.flat(b.object_colour()));
        x += 2 * r + 0.03;
      } else {  // books lying flat
        const double w = std::min(room_left, rng.uniform(0.15, 0.28));
        double z = z0;
        for (int j = 0, n = rng.uniform_int(1, 4); j < n && z + 0.06 < z0 + spacing - 0.02; ++j) {
          const double bt = rng.uniform(0.02, 0.05);
          Box& bk = b.box(at(x + w / 2, z + bt / 2, depth / 2), V3d(w, depth * 0.8, bt),
                          R * yaw_rotation(rng.uniform(-0.1, 0.1)), b.flat(b.object_colour()), false);
          bk.face_material[kPosY] = paper_material(b);
          z += bt;
        }
        x += w + 0.03;
      }
    }
  }
  const V2d c = room.on_wall(wall, s, 0, depth / 2).head<2>();
  const bool along_x = std::abs(room.tangent(wall).x()) > 0.5;
  b.occupy(footprint(c, along_x ? width : depth, along_x ? depth : width, 0).grown(0.05));
  return at(0, height / 2, depth);
}

Surface add_cabinet(SceneBuilder& b, const RoomFrame& room, int wall, double s, const V3d& size, int material) {
  Rng& rng = b.rng();
  const M3d R = room.furniture_rotation(wall);
  if (const int m = b.pick_model(FurnitureKind::kCabinet, V3d(size.x() * 1.15, std::max(0.65, size.y() * 1.3), size.z() * 1.4),
                                 V3d(size.x() * 0.5, 0.25, 0.35));
      m >= 0) {
    const FurnitureModel& f = b.model(m);
    const double w = f.size.x(), d = f.size.y(), h = f.size.z();
    if (b.place_model(m, room.on_wall(wall, s, 0, d / 2 + 0.01), R)) {
      const V3d top = room.on_wall(wall, s, f.drop_on_top > 0.2 ? f.drop_on_top : h, d / 2 + 0.01);
      const bool along_x = std::abs(room.tangent(wall).x()) > 0.5;
      b.occupy(footprint(top.head<2>(), along_x ? w : d, along_x ? d : w, 0).grown(0.05));
      return {top, V2d(w * 0.85, d * 0.8), std::atan2(-room.tangent(wall).y(), -room.tangent(wall).x())};
    }
  }
  const double w = size.x(), d = size.y(), h = size.z();
  b.box(room.on_wall(wall, s, h / 2 + 0.05, d / 2), V3d(w, d, h - 0.1), R, material, false);
  b.box(room.on_wall(wall, s, 0.025, d / 2 - 0.03), V3d(w - 0.04, d - 0.06, 0.05), R, b.flat(b.neutral(0.03, 0.1)), false);
  const int drawers = rng.uniform_int(1, 4);
  const int handle = b.flat(rng.chance(0.5) ? V3(0.6f, 0.6f, 0.58f) : V3(0.05f, 0.05f, 0.05f));
  const double dh = (h - 0.12) / drawers;
  const bool doors = rng.chance(0.4);
  for (int k = 0; k < drawers; ++k) {
    const double zc = 0.07 + dh * (k + 0.5);
    if (doors) {
      for (double side : {-1.0, 1.0}) {
        b.box(room.on_wall(wall, s + side * w / 4, zc, d + 0.008), V3d(w / 2 - 0.01, 0.016, dh - 0.01), R, material);
        b.box(room.on_wall(wall, s + side * 0.04, zc, d + 0.025), V3d(0.015, 0.02, std::min(0.15, dh * 0.5)), R, handle);
      }
    } else {
      b.box(room.on_wall(wall, s, zc, d + 0.008), V3d(w - 0.01, 0.016, dh - 0.01), R, material);
      b.box(room.on_wall(wall, s, zc + dh * 0.25, d + 0.025), V3d(std::min(0.2, w * 0.3), 0.02, 0.015), R, handle);
    }
  }
  const V3d top = room.on_wall(wall, s, h, d / 2);
  const V2d c = top.head<2>();
  const bool along_x = std::abs(room.tangent(wall).x()) > 0.5;
  b.occupy(footprint(c, along_x ? w : d, along_x ? d : w, 0).grown(0.05));
  // The top surface's local x runs along the wall.
  return {top, V2d(w, d), std::atan2(-room.tangent(wall).y(), -room.tangent(wall).x())};
}

void add_sofa(SceneBuilder& b, const RoomFrame& room, int wall, double s, double width, int fabric, int seats) {
  Rng& rng = b.rng();
  const M3d R = room.furniture_rotation(wall);
  if (const int m = b.pick_model(seats <= 1 ? FurnitureKind::kArmchair : FurnitureKind::kSofa,
                                 V3d(width * 1.1, 1.1, 1.2), V3d(width * 0.55, 0.5, 0.5));
      m >= 0) {
    const FurnitureModel& f = b.model(m);
    if (b.place_model(m, room.on_wall(wall, s, 0, f.size.y() / 2 + 0.03), R)) {
      const V2d c = room.on_wall(wall, s, 0, f.size.y() / 2 + 0.03).head<2>();
      const bool along_x = std::abs(room.tangent(wall).x()) > 0.5;
      b.occupy(footprint(c, along_x ? f.size.x() : f.size.y(), along_x ? f.size.y() : f.size.x(), 0).grown(0.05));
      return;
    }
  }
  const double d = rng.uniform(0.8, 0.95), base_h = rng.uniform(0.22, 0.28), seat_h = 0.42, arm = 0.18;
  auto at = [&](double along, double z, double out) { return room.on_wall(wall, s + along, z, out + 0.03); };
  b.box(at(0, base_h / 2, d / 2), V3d(width, d, base_h), R, fabric, false);
  b.box(at(0, 0.42, 0.1), V3d(width, 0.2, 0.84 - 0.0), R, fabric, false);  // back
  b.box(at(-width / 2 + arm / 2, 0.3, d / 2), V3d(arm, d, 0.6), R, fabric, false);
  b.box(at(width / 2 - arm / 2, 0.3, d / 2), V3d(arm, d, 0.6), R, fabric, false);
  const double inner = width - 2 * arm;
  for (int k = 0; k < seats; ++k) {
    const double cx = -inner / 2 + inner * (k + 0.5) / seats;
    b.box(at(cx, (base_h + seat_h) / 2, 0.2 + (d - 0.2) / 2), V3d(inner / seats - 0.01, d - 0.22, seat_h - base_h), R, fabric);
    b.box(at(cx, seat_h + 0.2, 0.28), V3d(inner / seats - 0.03, 0.14, 0.38),
          R * Eigen::AngleAxisd(-0.15, V3d::UnitX()).toRotationMatrix(), fabric);
  }
  const int pillows = rng.uniform_int(0, 3);
  for (int k = 0; k < pillows; ++k) {
    const int m = b.textured(TextureKind::kFabric, b.fabric_colour(), b.object_colour(), 0.002f);
    const double cx = rng.uniform(-inner / 2 + 0.25, inner / 2 - 0.25);
    b.box(at(cx, seat_h + 0.2, 0.42), V3d(0.42, 0.12, 0.4),
          R * Eigen::AngleAxisd(rng.uniform(-0.3, 0.3), V3d::UnitY()).toRotationMatrix() *
              Eigen::AngleAxisd(-0.3, V3d::UnitX()).toRotationMatrix(),
          m);
  }
  const V2d c = at(0, 0, d / 2).head<2>();
  const bool along_x = std::abs(room.tangent(wall).x()) > 0.5;
  b.occupy(footprint(c, along_x ? width : d, along_x ? d : width, 0).grown(0.05));
}

bool add_bed(SceneBuilder& b, const RoomFrame& room, WallSpots& spots, int wall) {
  const int m = b.pick_model(FurnitureKind::kBed, V3d(2.2, 2.4, 1.6), V3d(0.8, 1.6, 0.25));
  if (m < 0) return false;
  const FurnitureModel& f = b.model(m);
  double at;
  if (!spots.find(b.rng(), wall, f.size.x() + 0.2, true, false, &at)) return false;
  const V3d base = room.on_wall(wall, at, 0, f.size.y() / 2 + 0.02);
  const bool along_x = std::abs(room.tangent(wall).x()) > 0.5;
  const FloorRect r = footprint(base.head<2>(), along_x ? f.size.x() : f.size.y(), along_x ? f.size.y() : f.size.x(), 0);
  if (!b.is_free(r.grown(0.05))) return false;
  if (!b.place_model(m, base, room.furniture_rotation(wall))) return false;
  b.occupy(r.grown(0.05));
  spots.take(wall, at, f.size.x() + 0.2, true, false);
  b.target(base + V3d(0, 0, f.size.z() * 0.6), std::max(f.size.x(), f.size.y()) / 2, 2.0, 1, "bed");
  return true;
}

void add_plant(SceneBuilder& b, const V2d& xy, double height) {
  Rng& rng = b.rng();
  if (const int m = b.pick_model(FurnitureKind::kPlant, V3d(0.7, 0.7, height * 1.4), V3d(0.05, 0.05, height * 0.4));
      m >= 0 && b.place_model(m, V3d(xy.x(), xy.y(), 0), yaw_rotation(rng.uniform(0, 2 * M_PI)))) {
    b.occupy(FloorRect{xy.x() - 0.35, xy.y() - 0.35, xy.x() + 0.35, xy.y() + 0.35});
    return;
  }
  const double r = rng.uniform(0.1, 0.18), pot_h = std::min(height * 0.35, rng.uniform(0.2, 0.4));
  const int pot = rng.chance(0.5) ? b.surface(TextureKind::kConcrete, b.neutral(0.3, 0.6), b.neutral(0.2, 0.4), 0.002f)
                                  : b.flat(b.object_colour());
  b.cylinder(V3d(xy.x(), xy.y(), 0), r, pot_h, pot).cap_material = b.flat(V3(0.12f, 0.08f, 0.05f));
  const V3 green = hsv_to_linear(float(rng.uniform(0.22, 0.38)), float(rng.uniform(0.4, 0.8)), float(rng.uniform(0.3, 0.6)));
  const int leaves = b.textured(TextureKind::kLeaves, green, green * 0.2f, 0.003f);
  const double top = height - pot_h;
  b.cylinder(V3d(xy.x(), xy.y(), pot_h), 0.015, top * 0.6, b.flat(V3(0.2f, 0.13f, 0.07f)));
  const int blobs = rng.uniform_int(2, 5);
  for (int k = 0; k < blobs; ++k) {
    const double br = rng.uniform(0.35, 0.6) * std::min(0.45, top * 0.5);
    const double a = rng.uniform(0, 2 * M_PI), off = rng.uniform(0, 0.12);
    const double z = std::min(height - br, pot_h + top * rng.uniform(0.45, 0.85));
    b.sphere(V3d(xy.x() + off * std::cos(a), xy.y() + off * std::sin(a), std::max(pot_h + br, z)), br, leaves);
  }
  b.occupy(FloorRect{xy.x() - 0.35, xy.y() - 0.35, xy.x() + 0.35, xy.y() + 0.35});
}

void add_floor_lamp(SceneBuilder& b, const V2d& xy, double height) {
  Rng& rng = b.rng();
  if (const int m = b.pick_model(FurnitureKind::kLamp, V3d(0.6, 0.6, 2.1), V3d(0.1, 0.1, 1.0));
      m >= 0 && b.place_model(m, V3d(xy.x(), xy.y(), 0), yaw_rotation(rng.uniform(0, 2 * M_PI)))) {
    const double h = b.model(m).size.z();
    b.light(V3d(xy.x(), xy.y(), h - 0.05), Eigen::AngleAxisd(M_PI, V3d::UnitX()).toRotationMatrix(), V2d(0.25, 0.25),
            V3(1.1f, 0.9f, 0.65f) * 6.0f);
    b.occupy(FloorRect{xy.x() - 0.25, xy.y() - 0.25, xy.x() + 0.25, xy.y() + 0.25});
    return;
  }
  const int metal = b.flat(rng.chance(0.5) ? V3(0.04f, 0.04f, 0.04f) : V3(0.6f, 0.55f, 0.45f));
  b.cylinder(V3d(xy.x(), xy.y(), 0), 0.15, 0.025, metal);
  b.cylinder(V3d(xy.x(), xy.y(), 0.025), 0.012, height - 0.3, metal).bottom_cap = false;
  const V3 shade_colour = V3(0.8f, 0.72f, 0.55f);
  const int shade = b.textured(TextureKind::kFabric, shade_colour, shade_colour * 0.9f, 0.0015f, 0.5f);
  b.scene().materials[static_cast<std::size_t>(shade)].texture_emission = 0.6f;  // lit from within
  Cylinder& c = b.cylinder(V3d(xy.x(), xy.y(), height - 0.32), 0.2, 0.3, shade);
  c.top_cap = c.bottom_cap = false;
  b.light(V3d(xy.x(), xy.y(), height - 0.34), Eigen::AngleAxisd(M_PI, V3d::UnitX()).toRotationMatrix(), V2d(0.3, 0.3),
          V3(1.1f, 0.9f, 0.65f) * 6.0f);
  b.occupy(FloorRect{xy.x() - 0.25, xy.y() - 0.25, xy.x() + 0.25, xy.y() + 0.25});
}

void add_bin(SceneBuilder& b, const V2d& xy) {
  Cylinder& c = b.cylinder(V3d(xy.x(), xy.y(), 0), b.rng().uniform(0.12, 0.17), b.rng().uniform(0.28, 0.4),
                           b.flat(b.object_colour()));
  c.top_cap = false;
  b.occupy(FloorRect{xy.x() - 0.2, xy.y() - 0.2, xy.x() + 0.2, xy.y() + 0.2});
}

void add_rug(SceneBuilder& b, const V2d& c, const V2d& size, double yaw) {
  const TextureKind kind = b.rng().chance(0.5) ? TextureKind::kFabric : TextureKind::kCarpet;
  const int m = b.textured(kind, b.fabric_colour(), b.object_colour(), 0.003f);
  b.box(V3d(c.x(), c.y(), 0.004), V3d(size.x(), size.y(), 0.008), yaw, m, false);
}

void add_radiator(SceneBuilder& b, const RoomFrame& room, int wall, double s, double width) {
  const M3d R = room.furniture_rotation(wall);
  const int m = b.flat(b.neutral(0.7, 0.85));
  const int fins = static_cast<int>(width / 0.05);
  for (int k = 0; k < fins; ++k)
    b.box(room.on_wall(wall, s - width / 2 + (k + 0.5) * width / fins, 0.45, 0.06), V3d(0.03, 0.06, 0.6), R, m);
  b.box(room.on_wall(wall, s, 0.45, 0.035), V3d(width, 0.01, 0.58), R, m);
}

void add_television(SceneBuilder& b, const Surface& stand, double width) {
  const double h = width * 0.58;
  const int shell = b.flat(V3(0.02f, 0.02f, 0.022f));
  const V3d base = stand.world(0, -stand.size.y() / 2 + 0.12, 0);
  b.box(base + V3d(0, 0, 0.01), V3d(0.3, 0.2, 0.02), stand.yaw, shell);
  b.box(base + V3d(0, 0, 0.06), V3d(0.06, 0.04, 0.1), stand.yaw, shell);
  Box& tv = b.box(base + V3d(0, 0, 0.1 + h / 2), V3d(width, 0.05, h), stand.yaw, shell);
  tv.face_material[kPosY] = b.one_off(TextureKind::kScreen, V3(0.08f, 0.15f, 0.3f), V3::Zero(), 512, 256, 0.5f);
}

void add_monitor(SceneBuilder& b, const Surface& desk, double lx, double ly) {
  Rng& rng = b.rng();
  const double w = rng.uniform(0.48, 0.62), h = w * rng.uniform(0.56, 0.65);
  const int shell = b.flat(rng.chance(0.7) ? b.neutral(0.02, 0.06) : b.neutral(0.5, 0.7));
  const double yaw = desk.yaw + rng.uniform(-0.2, 0.2);
  b.box(desk.world(lx, ly, 0.006), V3d(0.22, 0.18, 0.012), yaw, shell);
  b.box(desk.world(lx, ly - 0.03, 0.12), V3d(0.05, 0.025, 0.22), yaw, shell);
  Box& screen = b.box(desk.world(lx, ly, 0.12 + h / 2), V3d(w, 0.035, h), yaw, shell);
  const V3 wallpaper = hsv_to_linear(float(rng.uniform()), float(rng.uniform(0.2, 0.6)), float(rng.uniform(0.2, 0.5)));
  screen.face_material[kPosY] = b.one_off(TextureKind::kScreen, wallpaper, V3::Zero(), 512, 256, 0.8f);
}

void add_keyboard(SceneBuilder& b, const Surface& desk, double lx, double ly) {
  const bool dark = b.rng().chance(0.6);
  const V3 key = dark ? V3(0.03f, 0.03f, 0.035f) : V3(0.65f, 0.65f, 0.62f);
  // Keys 19 mm apart: the tile texture has 8 tiles per side.
  const float texel = 0.019f * 8 / static_cast<float>(b.options().texture_size);
  const int keys = b.textured(TextureKind::kTiles, key, dark ? V3(0.12f, 0.12f, 0.12f) : V3(0.3f, 0.3f, 0.3f), texel);
  const double yaw = desk.yaw + b.rng().uniform(-0.15, 0.15);
  b.scene().textures[static_cast<std::size_t>(b.scene().materials[static_cast<std::size_t>(keys)].texture)].variant = 0;
  Box& k = b.box(desk.world(lx, ly, 0.012), V3d(0.44, 0.14, 0.024), yaw, b.flat(key));
  k.face_material[kPosZ] = keys;
  k.map.rotation = 0;
  b.box(desk.world(lx + 0.32, ly, 0.015), V3d(0.06, 0.1, 0.03), desk.yaw + b.rng().uniform(-0.3, 0.3), b.flat(key));  // mouse
}

int add_clutter(SceneBuilder& b, const Surface& s, int count, double margin) {
  Rng& rng = b.rng();
  std::vector<FloorRect> used;
  int placed = 0;
  const double hx = s.size.x() / 2 - margin, hy = s.size.y() / 2 - margin;
  for (int attempt = 0; attempt < count * 12 && placed < count; ++attempt) {
    const int kind = rng.pick_weighted({3, 2, 2, 1.5, 1.5, 1.5, 1.5, 1, 1, 1, 1});
    // Footprint of the item [m] (before its own yaw), chosen first so it can be placed.
    double fx = 0.1, fy = 0.1;
    double item_yaw = rng.uniform(-0.6, 0.6);
    switch (kind) {
      case 0: fx = rng.uniform(0.13, 0.22), fy = rng.uniform(0.18, 0.28); break;  // book(s)
      case 1: fx = rng.uniform(0.06, 0.3), fy = rng.uniform(0.06, 0.25); break;   // box
      case 2: fx = fy = 0.12; break;                                              // mug
      case 3: fx = fy = rng.uniform(0.05, 0.09); break;                           // can or bottle
      case 4: fx = fy = rng.uniform(0.06, 0.16); break;                           // fruit, ball
      case 5: fx = rng.uniform(0.12, 0.16), fy = 0.02; break;                     // pen
      case 6: fx = 0.21, fy = 0.297; break;                                       // paper
      case 7: fx = 0.075, fy = 0.15; break;                                       // phone
      case 8: fx = fy = rng.uniform(0.18, 0.26); break;                           // plate
      case 9: fx = rng.uniform(0.05, 0.1), fy = rng.uniform(0.05, 0.1); break;    // toy block
      default: fx = fy = rng.uniform(0.14, 0.2); break;                           // bowl
    }
    if (fx > 2 * hx || fy > 2 * hy) continue;
    const double lx = rng.uniform(-hx + fx / 2, hx - fx / 2), ly = rng.uniform(-hy + fy / 2, hy - fy / 2);
    const FloorRect r = footprint(V2d(lx, ly), fx, fy, item_yaw).grown(0.01);
    if (r.x0 < -hx - margin || r.x1 > hx + margin || r.y0 < -hy - margin || r.y1 > hy + margin) continue;
    bool free = true;
    for (const FloorRect& u : used) free = free && !u.overlaps(r);
    if (!free) continue;
    used.push_back(r);
    ++placed;
    const double yaw = s.yaw + item_yaw;
    const V3d base = s.world(lx, ly, 0);
    // A real small object (vase, lamp, kitchenware, ...) of about this footprint.
    if (const int m = b.pick_model(FurnitureKind::kSmall, V3d(fx * 1.3, fy * 1.3, 0.45), V3d(fx * 0.3, fy * 0.3, 0.01));
        m >= 0 && b.place_model(m, base, yaw_rotation(yaw)))
      continue;
    switch (kind) {
      case 0: {
        double z = 0;
        for (int k = 0, n = rng.uniform_int(1, 3); k < n; ++k) {
          const double t = rng.uniform(0.015, 0.045);
          Box& bk = b.box(base + V3d(0, 0, z + t / 2), V3d(fx * rng.uniform(0.85, 1.0), fy * rng.uniform(0.85, 1.0), t),
                          yaw + rng.uniform(-0.2, 0.2), b.flat(b.object_colour()), false);
          if (rng.chance(0.5)) bk.face_material[kPosZ] = b.one_off(TextureKind::kPoster, V3::Ones(), V3::Ones(), 256, 256);
          const int pages = b.flat(V3(0.75f, 0.73f, 0.68f));
          bk.face_material[kPosX] = bk.face_material[kPosY] = bk.face_material[kNegY] = pages;
          z += t;
        }
        break;
      }
      case 1: {
        const double h = rng.uniform(0.04, 0.25);
        const int m = rng.chance(0.5) ? b.surface(TextureKind::kConcrete, V3(0.45f, 0.32f, 0.2f), V3(0.35f, 0.24f, 0.14f), 0.0015f)
                                      : b.flat(b.object_colour());
        Box& bx = b.box(base + V3d(0, 0, h / 2), V3d(fx, fy, h), yaw, m, false);
        if (rng.chance(0.5)) bx.face_material[rng.uniform_int(0, 4)] = b.one_off(TextureKind::kPoster, V3::Ones(), V3::Ones(), 256, 256);
        break;
      }
      case 2: {
        const double r = rng.uniform(0.035, 0.045), h = rng.uniform(0.085, 0.11);
        Cylinder& c = b.cylinder(base, r, h, b.flat(b.object_colour()));
        c.cap_material = b.flat(V3(0.08f, 0.04f, 0.02f));
        c.bottom_cap = false;
        b.box(base + yaw_rotation(yaw) * V3d(r + 0.012, 0, h * 0.55), V3d(0.025, 0.012, h * 0.55), yaw, c.material);
        break;
      }
      case 3: {
        const double r = fx / 2, h = rng.uniform(0.1, 0.25);
        Cylinder& c = b.cylinder(base, r, h * 0.75, b.one_off(TextureKind::kPoster, V3::Ones(), V3::Ones(), 256, 128));
        c.bottom_cap = false;
        c.cap_material = b.flat(b.neutral(0.3, 0.7));
        if (h > 0.15) b.cylinder(base + V3d(0, 0, h * 0.75), r * 0.35, h * 0.25, b.flat(b.object_colour())).bottom_cap = false;
        break;
      }
      case 4: {
        const double r = fx / 2;
        const int m = rng.chance(0.3) ? b.textured(TextureKind::kFabric, b.object_colour(), b.object_colour(), 0.001f)
                                      : b.flat(b.object_colour());
        b.sphere(base + V3d(0, 0, r), r, m);
        break;
      }
      case 5: {
        const double r = rng.uniform(0.004, 0.006);
        b.cylinder(base + yaw_rotation(yaw) * V3d(-fx / 2, 0, r), r, fx, b.flat(b.object_colour()), lying_along(yaw));
        break;
      }
      case 6: {
        const int n = rng.uniform_int(1, 3);
        for (int k = 0; k < n; ++k) {
          Box& p = b.box(base + V3d(0, 0, 0.0008 + k * 0.0016), V3d(fx, fy, 0.0015), yaw + rng.uniform(-0.15, 0.15),
                         b.flat(V3(0.8f, 0.8f, 0.78f)), false);
          p.face_material[kPosZ] = b.one_off(TextureKind::kPaper, V3(0.82f, 0.82f, 0.8f), V3::Zero(), 256, 512);
        }
        break;
      }
      case 7: {
        Box& p = b.box(base + V3d(0, 0, 0.0045), V3d(fx, fy, 0.009), yaw, b.flat(V3(0.02f, 0.02f, 0.025f)), false);
        if (rng.chance(0.5)) p.face_material[kPosZ] = b.one_off(TextureKind::kScreen, b.object_colour(), V3::Zero(), 128, 256, 0.5f);
        break;
      }
      case 8: {
        b.cylinder(base, fx / 2, 0.015, b.flat(rng.chance(0.6) ? V3(0.8f, 0.8f, 0.78f) : b.object_colour())).bottom_cap = false;
        break;
      }
      case 9: {
        const double h = rng.uniform(0.04, 0.1);
        b.box(base + V3d(0, 0, h / 2), V3d(fx, fy, h), yaw, b.textured(TextureKind::kFabric, b.object_colour(), b.object_colour(), 0.0015f), false);
        break;
      }
      default: {
        Cylinder& bowl = b.cylinder(base, fx / 2, rng.uniform(0.05, 0.08), b.flat(b.object_colour()));
        bowl.bottom_cap = false;
        bowl.cap_material = b.flat(b.object_colour());
        break;
      }
    }
  }
  return placed;
}

}  // namespace df::synth
