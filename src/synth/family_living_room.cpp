// The living-room family: a sofa facing a television, a coffee table with clutter on a rug,
// armchair, bookcase, plants, floor lamp, framed pictures, parquet or carpet.
#include <cmath>

#include "synth/family_builders.h"
#include "synth/procedural_texture.h"

namespace df::synth {
using V2d = Eigen::Vector2d;
using V3d = Eigen::Vector3d;
using V3 = Eigen::Vector3f;

void build_living_room(SceneBuilder& b) {
  Rng& rng = b.rng();
  Scene& s = b.scene();
  const RoomFrame room{rng.uniform(4.5, 7.0), rng.uniform(4.0, 6.0), rng.uniform(2.5, 2.9)};
  RoomMaterials m;
  const V3 wall = b.wall_colour();
  m.wall = b.surface(rng.chance(0.8) ? TextureKind::kPlaster : TextureKind::kFabric, wall, wall * 0.8f, 0.003f, 0.8f);
  const V3 wood = b.wood_colour();
  m.floor = rng.chance(0.7) ? b.surface(TextureKind::kParquet, wood, wood * 0.45f, 0.003f)
                            : b.surface(TextureKind::kCarpet, b.fabric_colour(), b.fabric_colour(), 0.002f);
  m.ceiling = b.flat(V3(0.8f, 0.79f, 0.77f));
  m.skirting = b.flat(rng.chance(0.5) ? V3(0.75f, 0.75f, 0.73f) : wood);
  add_room_shell(b, room, m);
  add_lamp_grid(b, room, 1, room.width > 5 ? 2 : 1, float(rng.uniform(16, 26)));
  set_room_bounds(s, room, 0.5, 0.8, 1.8);

  WallSpots spots(room);
  // The sofa on one wall, the television opposite, the coffee table between them.
  const int sofa_wall = rng.uniform_int(0, 3), tv_wall = (sofa_wall + 2) % 4;
  const double span = room.wall_length(sofa_wall);
  const double sofa_w = std::min(span - 1.2, rng.uniform(1.6, 2.4));
  const double sofa_s = span / 2 + rng.uniform(-0.3, 0.3);
  const int fabric = b.textured(TextureKind::kFabric, b.fabric_colour(), b.fabric_colour(), 0.002f);
  add_sofa(b, room, sofa_wall, sofa_s, sofa_w, fabric, sofa_w > 2.0 ? 3 : 2);
  spots.take(sofa_wall, sofa_s, sofa_w + 0.2, true, false);
  const V3d sofa_front = room.on_wall(sofa_wall, sofa_s, 0.5, 1.0);
  b.target(sofa_front, sofa_w / 2, 1.8, 1, "sofa");

  const double tv_s = room.wall_length(tv_wall) - sofa_s;  // facing the sofa
  const int stand_m = b.surface(TextureKind::kWood, b.wood_colour(), b.wood_colour() * 0.6f, 0.002f, 0.8f);
  const Surface stand = add_cabinet(b, room, tv_wall, tv_s, V3d(rng.uniform(1.2, 1.8), 0.45, rng.uniform(0.45, 0.6)), stand_m);
  spots.take(tv_wall, tv_s, 1.9, true, false);
  add_television(b, stand, rng.uniform(0.9, 1.3));
  spots.take(tv_wall, tv_s, 1.4, false, true);
  Surface left = stand, right = stand;
  left.size.x() = right.size.x() = 0.3;
  left.centre = stand.world(-stand.size.x() / 2 + 0.15, 0, 0);
  right.centre = stand.world(stand.size.x() / 2 - 0.15, 0, 0);
  add_clutter(b, left, b.clutter(2));
  add_clutter(b, right, b.clutter(2));
  b.target(stand.centre + V3d(0, 0, 0.3), 0.7, 1.6, 1.5, "television");

  const V3d mid = 0.5 * (room.on_wall(sofa_wall, sofa_s, 0, 0.95) + room.on_wall(tv_wall, tv_s, 0, 0.45));
  const double yaw = wall_yaw(room, sofa_wall);
  add_rug(b, mid.head<2>(), V2d(rng.uniform(1.6, 2.6), rng.uniform(1.2, 1.8)), yaw + rng.uniform(-0.1, 0.1));
  const int table_top = rng.chance(0.4) ? b.surface(TextureKind::kMarble, b.neutral(0.5, 0.8), b.neutral(0.1, 0.3), 0.002f)
                                        : b.surface(TextureKind::kWood, b.wood_colour(), b.wood_colour() * 0.6f, 0.0015f);
  const Surface table = add_table(b, mid.head<2>(), yaw, V3d(rng.uniform(0.9, 1.3), rng.uniform(0.5, 0.7), rng.uniform(0.38, 0.46)),
                                  table_top, b.flat(b.neutral(0.03, 0.5)));
  add_clutter(b, table, b.clutter(rng.uniform(4, 9)));
  b.target(table.centre + V3d(0, 0, 0.1), 0.6, 1.0, 3, "coffee table");
  // The coffee table is the focus: the first target close motions centre on.
  std::swap(s.targets.front(), s.targets.back());

  // Armchair, bookcase, plants, floor lamp, window, door, pictures.
  for (int w : {(sofa_wall + 1) % 4, (sofa_wall + 3) % 4}) {
    double at;
    if (rng.chance(0.6) && spots.find(rng, w, 1.0, true, false, &at)) {
      add_sofa(b, room, w, at, 0.95, b.textured(TextureKind::kFabric, b.fabric_colour(), b.fabric_colour(), 0.002f), 1);
      spots.take(w, at, 1.1, true, false);
    }
  }
  // With real furniture, some living rooms are bed-sitting rooms (add_bed draws nothing without).
  add_bed(b, room, spots, (sofa_wall + 1) % 4) || add_bed(b, room, spots, (sofa_wall + 3) % 4);
  {
    const int w = rng.chance(0.5) ? (sofa_wall + 1) % 4 : (sofa_wall + 3) % 4;
    const double width = rng.uniform(0.8, 1.8);
    double at;
    if (spots.find(rng, w, width + 0.1, true, true, &at)) {
      const V3d front = add_bookcase(b, room, w, at, width, rng.uniform(1.4, 2.1), stand_m);
      spots.take(w, at, width + 0.1, true, true);
      b.target(front, width / 2, 1.6, 1.5, "bookcase");
    }
  }
  {
    const int w = (sofa_wall + rng.uniform_int(1, 3)) % 4;
    double at;
    const double ww = rng.uniform(1.0, 1.6), wh = rng.uniform(1.1, 1.5);
    if (spots.find(rng, w, ww + 0.2, false, true, &at)) {
      add_window(b, room, w, at, 0.9 + wh / 2, ww, wh, float(rng.uniform(4, 9)));
      spots.take(w, at, ww + 0.2, false, true);
    }
    const int dw = (w + 1) % 4;
    if (spots.find(rng, dw, 1.2, true, true, &at)) {
      add_door(b, room, dw, at, b.surface(TextureKind::kWood, b.wood_colour(), b.wood_colour() * 0.6f, 0.002f));
      spots.take(dw, at, 1.3, true, true);
    }
  }
  add_wall_art(b, room, spots, rng.uniform_int(2, 5));
  for (int k = 0, n = rng.uniform_int(1, 3); k < n; ++k) {
    const V2d xy(rng.chance(0.5) ? 0.4 : room.length - 0.4, rng.chance(0.5) ? 0.4 : room.width - 0.4);
    if (!b.is_free({xy.x() - 0.35, xy.y() - 0.35, xy.x() + 0.35, xy.y() + 0.35})) continue;
    if (k == 0 && rng.chance(0.7)) add_floor_lamp(b, xy, rng.uniform(1.5, 1.8));
    else add_plant(b, xy, rng.uniform(0.5, 1.5));
  }
  for (int k = 0, n = rng.uniform_int(0, 3); k < n; ++k) {  // footstools, side tables, toys on the floor
    const V2d xy(rng.uniform(0.6, room.length - 0.6), rng.uniform(0.6, room.width - 0.6));
    if (!b.is_free({xy.x() - 0.3, xy.y() - 0.3, xy.x() + 0.3, xy.y() + 0.3})) continue;
    if (rng.chance(0.5)) {
      const double r = rng.uniform(0.2, 0.3), h = rng.uniform(0.35, 0.55);
      b.cylinder(V3d(xy.x(), xy.y(), 0), r, h, b.flat(b.object_colour()));
      Surface top{V3d(xy.x(), xy.y(), h), V2d(r * 1.3, r * 1.3), 0};
      add_clutter(b, top, b.clutter(1));
    } else {
      b.box(V3d(xy.x(), xy.y(), 0.2), V3d(0.45, 0.45, 0.4), rng.uniform(0, M_PI), fabric, false);
    }
    b.occupy({xy.x() - 0.3, xy.y() - 0.3, xy.x() + 0.3, xy.y() + 0.3});
  }
}

}  // namespace df::synth
