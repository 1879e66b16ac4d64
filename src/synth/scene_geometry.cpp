#include "synth/scene_geometry.h"

#include <algorithm>
#include <cmath>

namespace df::synth {
namespace {
using V3 = Eigen::Vector3f;
constexpr float kPi = static_cast<float>(M_PI);

/// Facets around a circle of this radius so that the chord error stays below kChordTolerance.
int segments_for(double radius) {
  if (radius <= kChordTolerance) return 8;
  const double n = M_PI / std::acos(1.0 - kChordTolerance / radius);
  return std::clamp(static_cast<int>(std::ceil(n)), 8, 128);
}

class Builder {
 public:
  Builder(const Scene& scene, const std::vector<Eigen::Vector2i>& sizes) : scene_(scene), sizes_(sizes) {}
  SceneGeometry take() { return std::move(g_); }

  std::uint32_t vertex(const Eigen::Vector3d& p) {
    g_.vertices.push_back(p.cast<float>());
    return static_cast<std::uint32_t>(g_.vertices.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t patch) {
    g_.triangles.push_back({a, b, c});
    g_.triangle_patch.push_back(patch);
  }
  std::uint32_t add_patch(Patch p, const SurfaceMap& map) {
    set_mapping(p, map);
    p.group = static_cast<std::uint32_t>(g_.patches.size());
    g_.patches.push_back(p);
    return static_cast<std::uint32_t>(g_.patches.size() - 1);
  }

  /// A planar rectangle with corners c00 (u, v = 0, 0), c10, c01, c11 (already in the world).
  void plane(const Eigen::Vector3d& c00, const Eigen::Vector3d& c10, const Eigen::Vector3d& c01,
             const Eigen::Vector3d& c11, int material, const SurfaceMap& map) {
    Patch p;
    p.shape = PatchShape::kPlane;
    p.origin = c00.cast<float>();
    const Eigen::Vector3d eu = c10 - c00, ev = c01 - c00;
    p.extent = Eigen::Vector2f(static_cast<float>(eu.norm()), static_cast<float>(ev.norm()));
    const Eigen::Vector3d u = eu.normalized(), v = ev.normalized();
    p.axes.col(0) = u.cast<float>();
    p.axes.col(1) = v.cast<float>();
    p.axes.col(2) = u.cross(v).normalized().cast<float>();
    p.material = material;
    const std::uint32_t id = add_patch(p, map);
    const std::uint32_t a = vertex(c00), b = vertex(c10), c = vertex(c01), d = vertex(c11);
    triangle(a, b, d, id);
    triangle(a, d, c, id);
  }

  void quad(const Quad& q) {
    const Eigen::Vector3d hx = q.pose.rotation().col(0) * (0.5 * q.size.x());
    const Eigen::Vector3d hy = q.pose.rotation().col(1) * (0.5 * q.size.y());
    const Eigen::Vector3d c = q.pose.translation();
    plane(c - hx - hy, c + hx - hy, c - hx + hy, c + hx + hy, q.material, q.map);
  }

  /// Every triangle a planar patch: (u, v) along its longest edge and across, origin at the
  /// corner of its bounding rectangle; the texture mapping reproduces the mesh's texture
  /// coordinates exactly (affine per triangle), in texels of the material's texture.
  void mesh(const MeshObject& m) {
    if (!m.shape) return;
    const MeshShape& sh = *m.shape;
    const Eigen::Matrix3f R = m.pose.rotation().cast<float>();
    const V3 t = m.pose.translation().cast<float>();
    const std::uint32_t group = static_cast<std::uint32_t>(g_.patches.size());
    for (std::size_t k = 0; k < sh.triangles(); ++k) {
      V3 p[3];
      for (int i = 0; i < 3; ++i) p[i] = R * sh.vertices[3 * k + i] + t;
      const V3 n3 = (p[1] - p[0]).cross(p[2] - p[0]);
      if (n3.norm() < 1e-9f) continue;  // degenerate
      int e = 0;  // longest edge from p[e] to p[(e+1)%3]
      float best = -1;
      for (int i = 0; i < 3; ++i) {
        const float l = (p[(i + 1) % 3] - p[i]).squaredNorm();
        if (l > best) best = l, e = i;
      }
      const V3 u = (p[(e + 1) % 3] - p[e]).normalized(), n = n3.normalized(), v = n.cross(u);
      Eigen::Vector2f q[3];
      Eigen::Vector2f lo(1e30f, 1e30f), hi(-1e30f, -1e30f);
      for (int i = 0; i < 3; ++i) {
        q[i] = Eigen::Vector2f((p[i] - p[0]).dot(u), (p[i] - p[0]).dot(v));
        lo = lo.cwiseMin(q[i]), hi = hi.cwiseMax(q[i]);
      }
      Patch pt;
      pt.shape = PatchShape::kPlane;
      pt.origin = p[0] + lo.x() * u + lo.y() * v;
      pt.axes.col(0) = u, pt.axes.col(1) = v, pt.axes.col(2) = n;
      pt.extent = (hi - lo).cwiseMax(Eigen::Vector2f(1e-4f, 1e-4f));
      pt.centre_uv = (q[0] + q[1] + q[2]) / 3.0f - lo;
      const std::uint16_t local = sh.triangle_material.empty() ? 0 : sh.triangle_material[k];
      pt.material = local < m.materials.size() ? m.materials[local] : 0;
      const int tex = scene_.materials[static_cast<std::size_t>(pt.material)].texture;
      pt.tex_matrix.setZero();
      pt.tex_offset.setZero();
      pt.texels_per_metre = 1;
      if (tex >= 0 && !sh.uvs.empty()) {
        const Eigen::Vector2i size = sizes_[static_cast<std::size_t>(tex)];
        Eigen::Vector2f T[3];
        for (int i = 0; i < 3; ++i) {
          const Eigen::Vector2f w = sh.uvs[3 * k + i];
          T[i] = Eigen::Vector2f(w.x() * float(size.x()), (1.0f - w.y()) * float(size.y()));
          q[i] -= lo;
        }
        Eigen::Matrix2f Q, Tm;
        Q << q[1] - q[0], q[2] - q[0];
        Tm << T[1] - T[0], T[2] - T[0];
        if (std::abs(Q.determinant()) > 1e-12f) {
          pt.tex_matrix = Tm * Q.inverse();
          pt.tex_offset = T[0] - pt.tex_matrix * q[0];
          pt.texels_per_metre = std::max(std::sqrt(std::abs(pt.tex_matrix.determinant())), 1e-3f);
        }
      }
      pt.group = group;
      pt.mesh_triangle = true;
      g_.patches.push_back(pt);
      const std::uint32_t id = static_cast<std::uint32_t>(g_.patches.size() - 1);
      const std::uint32_t a = vertex(p[0].cast<double>()), b = vertex(p[1].cast<double>()), c = vertex(p[2].cast<double>());
      triangle(a, b, c, id);
    }
  }

  void box(const Box& b) {
    // Corners computed once and shared by the faces, so that neighbouring faces meet exactly.
    Eigen::Vector3d corner[8];
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d l((i & 1 ? 0.5 : -0.5) * b.size.x(), (i & 2 ? 0.5 : -0.5) * b.size.y(),
                              (i & 4 ? 0.5 : -0.5) * b.size.z());
      corner[i] = b.pose * l;
    }
    auto mat = [&](int face) { return b.face_material[face] >= 0 ? b.face_material[face] : b.material; };
    // (c00, c10, c01, c11) per face with u × v the outward normal and v up on the side faces.
    plane(corner[1], corner[3], corner[5], corner[7], mat(kPosX), b.map);  // +x: u = +y
    plane(corner[2], corner[0], corner[6], corner[4], mat(kNegX), b.map);  // −x: u = −y
    plane(corner[3], corner[2], corner[7], corner[6], mat(kPosY), b.map);  // +y: u = −x
    plane(corner[0], corner[1], corner[4], corner[5], mat(kNegY), b.map);  // −y: u = +x
    plane(corner[4], corner[5], corner[6], corner[7], mat(kPosZ), b.map);  // +z: u = +x, v = +y
    if (b.bottom) plane(corner[2], corner[3], corner[0], corner[1], mat(kNegZ), b.map);  // −z: v = −y
  }

  void disk(const SE3d& pose, double z, double radius, bool up, int n, int material, const SurfaceMap& map) {
    const Eigen::Matrix3d R = pose.rotation();
    const Eigen::Vector3d centre = pose * Eigen::Vector3d(0, 0, z);
    const Eigen::Vector3d ex = R.col(0), ey = up ? R.col(1) : Eigen::Vector3d(-R.col(1));
    Patch p;
    p.shape = PatchShape::kPlane;
    p.origin = (centre - radius * ex - radius * ey).cast<float>();
    p.axes.col(0) = ex.cast<float>();
    p.axes.col(1) = ey.cast<float>();
    p.axes.col(2) = ex.cross(ey).cast<float>();
    p.extent = Eigen::Vector2f::Constant(static_cast<float>(2 * radius));
    p.material = material;
    const std::uint32_t id = add_patch(p, map);
    const std::uint32_t c = vertex(centre);
    std::vector<std::uint32_t> ring(n);
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      ring[i] = vertex(pose * Eigen::Vector3d(radius * std::cos(a), radius * std::sin(a), z));
    }
    for (int i = 0; i < n; ++i) triangle(c, ring[i], ring[(i + 1) % n], id);
  }

  void cylinder(const Cylinder& cy) {
    const int n = segments_for(cy.radius);
    Patch p;
    p.shape = PatchShape::kCylinder;
    p.origin = cy.pose.translation().cast<float>();
    p.axes = cy.pose.rotation().cast<float>();
    p.radius = static_cast<float>(cy.radius);
    p.extent = Eigen::Vector2f(static_cast<float>(2 * M_PI * cy.radius), static_cast<float>(cy.height));
    p.material = cy.material;
    const std::uint32_t id = add_patch(p, cy.map);
    std::vector<std::uint32_t> bottom(n), top(n);
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      const double x = cy.radius * std::cos(a), y = cy.radius * std::sin(a);
      bottom[i] = vertex(cy.pose * Eigen::Vector3d(x, y, 0));
      top[i] = vertex(cy.pose * Eigen::Vector3d(x, y, cy.height));
    }
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      triangle(bottom[i], bottom[j], top[j], id);
      triangle(bottom[i], top[j], top[i], id);
    }
    const int cap = cy.cap_material >= 0 ? cy.cap_material : cy.material;
    if (cy.top_cap) disk(cy.pose, cy.height, cy.radius, true, n, cap, cy.map);
    if (cy.bottom_cap) disk(cy.pose, 0, cy.radius, false, n, cap, cy.map);
  }

  void sphere(const Sphere& s) {
    const int n = segments_for(s.radius), m = std::max(4, n / 2);
    Patch p;
    p.shape = PatchShape::kSphere;
    p.origin = s.centre.cast<float>();
    p.radius = static_cast<float>(s.radius);
    p.extent = Eigen::Vector2f(static_cast<float>(2 * M_PI * s.radius), static_cast<float>(M_PI * s.radius));
    p.material = s.material;
    const std::uint32_t id = add_patch(p, s.map);
    const std::uint32_t south = vertex(s.centre - Eigen::Vector3d(0, 0, s.radius));
    const std::uint32_t north = vertex(s.centre + Eigen::Vector3d(0, 0, s.radius));
    std::vector<std::uint32_t> rings(static_cast<std::size_t>(n) * (m - 1));
    for (int j = 1; j < m; ++j) {
      const double theta = M_PI * j / m;  // from the south pole
      for (int i = 0; i < n; ++i) {
        const double a = 2 * M_PI * i / n;
        rings[static_cast<std::size_t>(j - 1) * n + i] =
            vertex(s.centre + s.radius * Eigen::Vector3d(std::sin(theta) * std::cos(a), std::sin(theta) * std::sin(a),
                                                         -std::cos(theta)));
      }
    }
    auto at = [&](int j, int i) { return rings[static_cast<std::size_t>(j - 1) * n + (i % n)]; };
    for (int i = 0; i < n; ++i) {
      triangle(south, at(1, i + 1), at(1, i), id);
      triangle(north, at(m - 1, i), at(m - 1, i + 1), id);
      for (int j = 1; j + 1 < m; ++j) {
        triangle(at(j, i), at(j, i + 1), at(j + 1, i + 1), id);
        triangle(at(j, i), at(j + 1, i + 1), at(j + 1, i), id);
      }
    }
  }

 private:
  void set_mapping(Patch& p, const SurfaceMap& map) {
    const Material& m = scene_.materials[static_cast<std::size_t>(p.material)];
    if (m.texture < 0) return;
    const TextureSpec& t = scene_.textures[static_cast<std::size_t>(m.texture)];
    const Eigen::Vector2f size = sizes_[static_cast<std::size_t>(m.texture)].cast<float>();
    if (map.fit || t.one_off()) {
      // Once over the face, upright: v grows upwards, texture rows downwards.
      const Eigen::Vector2f ext = p.extent.cwiseMax(1e-6f);
      p.tex_matrix << size.x() / ext.x(), 0, 0, -size.y() / ext.y();
      p.tex_offset = Eigen::Vector2f(0, size.y());
    } else {
      const float s = 1.0f / std::max(t.texel_size, 1e-5f), c = std::cos(map.rotation), n = std::sin(map.rotation);
      p.tex_matrix << s * c, -s * n, s * n, s * c;
      p.tex_offset = map.offset;
    }
    p.texels_per_metre = std::sqrt(std::abs(p.tex_matrix.determinant()));
  }

  const Scene& scene_;
  const std::vector<Eigen::Vector2i>& sizes_;
  SceneGeometry g_;
};
}  // namespace

SceneGeometry tessellate_scene(const Scene& scene, const std::vector<Eigen::Vector2i>& texture_sizes) {
  Builder b(scene, texture_sizes);
  for (const Quad& q : scene.quads) b.quad(q);
  for (const Box& x : scene.boxes) b.box(x);
  for (const Cylinder& c : scene.cylinders) b.cylinder(c);
  for (const Sphere& s : scene.spheres) b.sphere(s);
  for (const MeshObject& m : scene.meshes) b.mesh(m);
  return b.take();
}

void surface_coordinates(const Patch& p, const Eigen::Vector3f& x, Eigen::Vector2f* uv, Eigen::Vector3f* normal) {
  const V3 d = x - p.origin;
  if (p.shape == PatchShape::kPlane) {
    *uv = Eigen::Vector2f(d.dot(p.axes.col(0)), d.dot(p.axes.col(1)));
    *normal = p.axes.col(2);
    return;
  }
  const V3 l = p.axes.transpose() * d;
  const float phi = std::atan2(l.y(), l.x()) + kPi;  // [0, 2π]
  if (p.shape == PatchShape::kCylinder) {
    *uv = Eigen::Vector2f(p.radius * phi, l.z());
    const float r = std::max(std::hypot(l.x(), l.y()), 1e-9f);
    *normal = p.axes * V3(l.x() / r, l.y() / r, 0);
  } else {
    const float r = std::max(l.norm(), 1e-9f);
    const float theta = std::acos(std::clamp(-l.z() / r, -1.0f, 1.0f));  // 0 at the south pole
    *uv = Eigen::Vector2f(p.radius * phi, p.radius * theta);
    *normal = p.axes * (l / r);
  }
}

Eigen::Vector3f surface_point(const Patch& p, const Eigen::Vector2f& uv, Eigen::Vector3f* normal) {
  if (p.shape == PatchShape::kPlane) {
    *normal = p.axes.col(2);
    return p.origin + uv.x() * p.axes.col(0) + uv.y() * p.axes.col(1);
  }
  const float phi = uv.x() / std::max(p.radius, 1e-9f) - kPi;
  if (p.shape == PatchShape::kCylinder) {
    const V3 n(std::cos(phi), std::sin(phi), 0);
    *normal = p.axes * n;
    return p.origin + p.axes * V3(p.radius * n.x(), p.radius * n.y(), uv.y());
  }
  const float theta = uv.y() / std::max(p.radius, 1e-9f);
  const V3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), -std::cos(theta));
  *normal = p.axes * n;
  return p.origin + p.radius * (p.axes * n);
}

}  // namespace df::synth
