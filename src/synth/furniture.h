#pragma once
// Furniture, fittings and clutter, built from boxes, quads, cylinders and spheres with the
// SceneBuilder. Sizes are those of real furniture (a desk top at 0.72–0.76 m, a door 0.9 × 2.05 m,
// a mug 9–11 cm tall), randomised within ranges so that no two scenes are alike.
#include <Eigen/Core>
#include <string>

#include "synth/scene_builder.h"

namespace df::synth {

/// The top surface of a table, desk, cabinet or shelf board, where clutter goes.
struct Surface {
  Eigen::Vector3d centre{0, 0, 0};  ///< [m] centre of the top face
  Eigen::Vector2d size{1, 1};       ///< [m] along its local x and y
  double yaw = 0;                   ///< [rad] its local x is the world x turned by yaw
  Eigen::Vector3d world(double lx, double ly, double lz = 0) const;
};

/// The shell of a room: floor, ceiling and walls (facing inwards), skirting boards.
struct RoomMaterials {
  int floor = 0, wall = 0, ceiling = 0, skirting = 0;
};
void add_room_shell(SceneBuilder& b, const RoomFrame& room, const RoomMaterials& m);

/// A ceiling panel lamp (emissive quad) with its area light, centred at (x, y).
void add_ceiling_lamp(SceneBuilder& b, const RoomFrame& room, double x, double y, const Eigen::Vector2d& size,
                      const Eigen::Vector3f& radiance);
/// A window at (s, z) of a wall (z its centre) showing a bright view, with frame, sill and
/// daylight coming in.
void add_window(SceneBuilder& b, const RoomFrame& room, int wall, double s, double z, double width, double height,
                float daylight);
/// A door leaf with frame and handle, its centre at s along the wall.
void add_door(SceneBuilder& b, const RoomFrame& room, int wall, double s, int material);
/// A poster or framed picture on a wall; returns its material.
int add_picture(SceneBuilder& b, const RoomFrame& room, int wall, double s, double z, double width, double height,
                bool framed);

/// A table (top plus four legs or two side panels); returns its top surface.
Surface add_table(SceneBuilder& b, const Eigen::Vector2d& centre, double yaw, const Eigen::Vector3d& size,
                  int top_material, int leg_material, bool panel_legs = false);
void add_chair(SceneBuilder& b, const Eigen::Vector2d& centre, double yaw, int seat_material, int frame_material);
/// A bookcase against a wall, filled with rows of books, boxes and ornaments; returns its front.
Eigen::Vector3d add_bookcase(SceneBuilder& b, const RoomFrame& room, int wall, double s, double width, double height,
                             int wood);
/// A chest of drawers against a wall; returns its top surface.
Surface add_cabinet(SceneBuilder& b, const RoomFrame& room, int wall, double s, const Eigen::Vector3d& size, int material);
void add_sofa(SceneBuilder& b, const RoomFrame& room, int wall, double s, double width, int fabric, int seats);
/// A real bed (furniture catalogue) with its head against a free stretch of `wall`; false when
/// the catalogue has none or there is no room (nothing placed: beds have no procedural version).
bool add_bed(SceneBuilder& b, const RoomFrame& room, WallSpots& spots, int wall);
void add_plant(SceneBuilder& b, const Eigen::Vector2d& xy, double height);
void add_floor_lamp(SceneBuilder& b, const Eigen::Vector2d& xy, double height);
void add_bin(SceneBuilder& b, const Eigen::Vector2d& xy);
void add_rug(SceneBuilder& b, const Eigen::Vector2d& centre, const Eigen::Vector2d& size, double yaw);
void add_radiator(SceneBuilder& b, const RoomFrame& room, int wall, double s, double width);
/// A television on the wall side of a surface (a low cabinet), facing the room.
void add_television(SceneBuilder& b, const Surface& stand, double width);
/// A monitor at (lx, ly) of a desk, facing the desk's local +y.
void add_monitor(SceneBuilder& b, const Surface& desk, double lx, double ly);
void add_keyboard(SceneBuilder& b, const Surface& desk, double lx, double ly);

/// Puts up to `count` small objects (books, boxes, mugs, cans, fruit, pens, paper, phones,
/// plates, toys) on a surface without overlaps, keeping `margin` [m] from its edges. Returns how
/// many were placed.
int add_clutter(SceneBuilder& b, const Surface& s, int count, double margin = 0.03);

}  // namespace df::synth
