#include "proctex/surface/direction_field.h"
#include "proctex/render/detail/shading.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "proctex/render/detail/fields.h"
#include "proctex/render/detail/optics.h"
#include "proctex/vm/batch.h"

namespace proctex::render::detail {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

Vec3f ray_origin(const RTCRayHit& r) { return vec3(r.ray.org_x, r.ray.org_y, r.ray.org_z); }
Vec3f ray_direction(const RTCRayHit& r) { return vec3(r.ray.dir_x, r.ray.dir_y, r.ray.dir_z); }

// A per-thread list that keeps its elements from call to call: push() hands out the next one
// without clearing it (the caller writes every field), where emplace_back would zero it first.
template <class T>
class Scratch {
 public:
  T& push() {
    if (count_ == items_.size()) items_.resize(std::max<std::size_t>(64, 2 * count_));
    return items_[count_++];
  }
  void clear() { count_ = 0; }
  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  T* data() { return items_.data(); }
  T& operator[](std::size_t i) { return items_[i]; }
  const T* begin() const { return items_.data(); }
  const T* end() const { return items_.data() + count_; }

 private:
  std::vector<T> items_;
  std::size_t count_ = 0;
};

// The surface facts of one hit, in world space, after its texture ran.
struct Surface {
  int lane;
  Vec3f position, shading_normal, geometric_normal, view, albedo;
  float diffuse, specular, exponent, reflectivity, transmission, ior;
  bool entering = true;
};

// Object-space shading inputs of the lanes of one object's batch.
struct ShadingInputs {
  std::vector<float> planes;  // P(3) N(3) uv(2) I(3) Cd(4) gl_FragCoord(2), each `count` long
  std::size_t count = 0;
  // Every plane is written for every lane before it is read, so old contents need no clearing.
  void resize(std::size_t n) {
    count = n;
    planes.resize(17 * n);
  }
  float* at(int plane) { return planes.data() + static_cast<std::size_t>(plane) * count; }
};

// Surface point, normal and uv of a hit in object space.
struct ObjectHit {
  Vec3f p, n;
  Vec2f uv;
  Vec4f color;  // the mesh's vertex colour, when the texture reads it
  SurfaceGeometry geometry;  // when the texture reads it (geometry_inputs.h)
};

// Bump mapping from a height h on the surface (Mikkelsen 2010, "Bump mapping unparametrized
// surfaces on the GPU"): with the screen derivatives of P and h over each 2x2 quad, the surface
// gradient of h is (dh/dx (dP/dy x N) + dh/dy (N x dP/dx)) / (dP/dx . (dP/dy x N)), and the
// bumped normal is N minus it. `normal` holds the texture's normal output (Nout, or N), and is
// replaced. Lanes 4q .. 4q+3 are the quad (x, y), (x+1, y), (x, y+1), (x+1, y+1), y up.
void bump_from_height(ShadingInputs& in, const float* height, float* normal[3], std::size_t m) {
  for (std::size_t q = 0; q + 3 < m; q += 4) {
    const Vec3f p0 = vec3(in.at(0)[q], in.at(1)[q], in.at(2)[q]);
    const Vec3f dpdx = vec3(in.at(0)[q + 1], in.at(1)[q + 1], in.at(2)[q + 1]) - p0;
    const Vec3f dpdy = vec3(in.at(0)[q + 2], in.at(1)[q + 2], in.at(2)[q + 2]) - p0;
    const float dhdx = height[q + 1] - height[q], dhdy = height[q + 2] - height[q];
    for (std::size_t s = q; s < q + 4; ++s) {
      const Vec3f n = normalize(vec3(normal[0][s], normal[1][s], normal[2][s]));
      const Vec3f r1 = cross(dpdy, n), r2 = cross(n, dpdx);
      const float det = dot(dpdx, r1);
      if (!(std::abs(det) > 1e-20f)) continue;
      const Vec3f gradient = (r1 * dhdx + r2 * dhdy) * (1.0f / det);
      const Vec3f bumped = normalize(n - gradient);
      for (int c = 0; c < 3; ++c) normal[c][s] = bumped[c];
    }
  }
}

// An object-space normal in world space: by the transpose of the world-to-object map (the
// inverse transpose of the object's transform), which the object keeps, so nothing is inverted
// per hit.
Vec3f world_normal(const PreparedObject& o, const Vec3f& n) {
  if (o.identity) return normalize(n);
  const auto& m = o.to_object.m;
  return normalize(vec3(m[0][0] * n[0] + m[1][0] * n[1] + m[2][0] * n[2],
                        m[0][1] * n[0] + m[1][1] * n[1] + m[2][1] * n[2],
                        m[0][2] * n[0] + m[1][2] * n[1] + m[2][2] * n[2]));
}

// The geodesic distance and its direction at a triangle hit with normal n, from its corners';
// -1 and zero where a corner is unreached.
void interpolate_geodesic(const PreparedObject& o, const RTCRayHit& r, const Vec3f& n, SurfaceGeometry& g) {
  const auto& tri = o.mesh.triangles[r.hit.primID];
  const float b1 = r.hit.u, b2 = r.hit.v, b0 = 1.0f - b1 - b2;
  const auto& d = o.vertex_geodesic;
  if (d[tri[0]] < 0.0f || d[tri[1]] < 0.0f || d[tri[2]] < 0.0f) {
    g.geodesic = -1.0f;
    return;
  }
  g.geodesic = d[tri[0]] * b0 + d[tri[1]] * b1 + d[tri[2]] * b2;
  const auto& dir = o.vertex_geodesic_dir;  // empty when the texture does not read it
  if (!dir.empty()) g.geodesic_dir = surface::tangent_direction(dir[tri[0]] * b0 + dir[tri[1]] * b1 + dir[tri[2]] * b2, n);
}

ObjectHit object_hit(const PreparedObject& o, const RTCRayHit& r) {
  ObjectHit h;
  const Vec3f origin = o.identity ? ray_origin(r) : o.to_object.point(ray_origin(r));
  const Vec3f dir = o.identity ? ray_direction(r) : o.to_object.vector(ray_direction(r));
  if (!o.triangles) {
    h.p = origin + dir * r.ray.tfar;
    h.n = normalize(vec3(r.hit.Ng_x, r.hit.Ng_y, r.hit.Ng_z));
    h.uv = Vec2f{{r.hit.u, r.hit.v}};
    if (o.needs_curvature) h.geometry.curvature = shape_curvature(o.source->shape, h.p, h.n);
    if (o.needs_geodesic) {
      if (!o.geodesic_samples) {
        const ShapeGeodesic g = *shape_geodesic(o.source->shape, h.p, o.geodesic_sources);
        h.geometry.geodesic = g.distance;
        h.geometry.geodesic_dir = g.direction;
      }
    }
    return h;
  }
  if (o.projected_torus) {
    // The nearest point of the true torus: out from the tube's centre circle. The mesh point is
    // taken along the ray, not from the triangle's vertices: fetching those missed the cache.
    const Vec3f q = origin + dir * r.ray.tfar;
    const Shape& shape = o.source->shape;
    const Vec3f ring_dir = normalize(vec3(q[0], 0.0f, q[2]));
    const Vec3f ring = ring_dir * shape.radius;
    h.n = normalize(q - ring);
    h.p = ring + h.n * shape.minor_radius;
    h.uv = Vec2f{};
    if (o.needs_uv) {  // shapes.h's torus uv
      const float around = std::atan2(q[2], q[0]);
      const float tube = std::atan2(h.n[1], dot(h.n, ring_dir));
      constexpr float kTwoPi = 6.28318530717958647692f;
      h.uv = Vec2f{{around < 0.0f ? around / kTwoPi + 1.0f : around / kTwoPi,
                    tube < 0.0f ? tube / kTwoPi + 1.0f : tube / kTwoPi}};
    }
    if (o.needs_curvature) h.geometry.curvature = shape_curvature(shape, h.p, h.n);
    if (o.needs_geodesic) interpolate_geodesic(o, r, h.n, h.geometry);
    return h;
  }
  const auto& tri = o.mesh.triangles[r.hit.primID];
  const float b1 = r.hit.u, b2 = r.hit.v, b0 = 1.0f - b1 - b2;
  const auto& pos = o.mesh.positions;
  // A deformed object is textured at its undeformed (rest) point, so the texture sticks.
  const auto& at = o.rest.empty() ? pos : o.rest;
  h.p = at[tri[0]] * b0 + at[tri[1]] * b1 + at[tri[2]] * b2;
  if (o.mesh.normals.size() == pos.size()) {
    const auto& nn = o.mesh.normals;
    h.n = normalize(nn[tri[0]] * b0 + nn[tri[1]] * b1 + nn[tri[2]] * b2);
  } else {
    h.n = normalize(cross(pos[tri[1]] - pos[tri[0]], pos[tri[2]] - pos[tri[0]]));
  }
  if (o.mesh.uv.size() == pos.size()) {
    const auto& uv = o.mesh.uv;
    h.uv = uv[tri[0]] * b0 + uv[tri[1]] * b1 + uv[tri[2]] * b2;
  } else {
    h.uv = Vec2f{{b1, b2}};
  }
  if (o.needs_color) {
    const auto& c = o.mesh.colors;
    h.color = c[tri[0]] * b0 + c[tri[1]] * b1 + c[tri[2]] * b2;
  }
  if (!o.vertex_curvature.empty()) {
    const auto& k = o.vertex_curvature;
    h.geometry.curvature = surface::interpolate_curvature(k[tri[0]], k[tri[1]], k[tri[2]], b0, b1, b2, h.n);
  }
  if (o.needs_geodesic) interpolate_geodesic(o, r, h.n, h.geometry);
  return h;
}

}  // namespace

void set_ray(RTCRayHit& r, const Vec3f& origin, const Vec3f& direction, float tnear) {
  r.ray.org_x = origin[0];
  r.ray.org_y = origin[1];
  r.ray.org_z = origin[2];
  r.ray.dir_x = direction[0];
  r.ray.dir_y = direction[1];
  r.ray.dir_z = direction[2];
  r.ray.tnear = tnear;
  r.ray.tfar = kInfinity;
  r.ray.mask = 0xffffffffu;
  r.ray.time = 0.0f;
  r.ray.id = 0;
  r.ray.flags = 0;
  r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  r.hit.primID = RTC_INVALID_GEOMETRY_ID;
  r.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
}

void Generation::add(const Vec3f& origin, const Vec3f& direction, float tnear, int sample_index,
                     const Vec3f& weight) {
  RTCRayHit r;
  set_ray(r, origin, direction, tnear);
  rays.push_back(r);
  sample.push_back(sample_index);
  throughput.push_back(weight);
}

Shaders::Shaders(const PreparedScene& scene, float time)
    : scene_(scene), time_(time), objects_(scene.objects.size()) {}

texture::Evaluator* Shaders::object(std::size_t index) {
  const PreparedTexture& t = scene_.objects[index].texture;
  if (!t.texture) return nullptr;
  if (!objects_[index]) {
    texture::EvaluatorOptions options;
    options.time = time_;
    objects_[index] = std::make_unique<texture::Evaluator>(*t.texture, *t.parameters, options);
  }
  return objects_[index].get();
}

texture::Evaluator* Shaders::sky() {
  const PreparedTexture& t = scene_.sky;
  if (!t.texture) return nullptr;
  if (!sky_) {
    texture::EvaluatorOptions options;
    options.time = time_;
    sky_ = std::make_unique<texture::Evaluator>(*t.texture, *t.parameters, options);
  }
  return sky_.get();
}

void shade(const PreparedScene& scene, RTCScene embree, Shaders& shaders, Generation& gen,
           Generation& next, std::vector<Sample>& samples, ShadeStats& stats) {
  const Scene& description = *scene.scene;
  const float frame_height = static_cast<float>(description.settings.height);  // gl_FragCoord's y is from the bottom
  const std::size_t n = gen.size();
  next.clear();
  next.quads = false;
  next.depth = gen.depth + 1;
  if (n == 0) return;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  if (gen.quads) context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect1M(embree, &context, gen.rays.data(), static_cast<unsigned>(n), sizeof(RTCRayHit));
  stats.rays += static_cast<double>(n);

  // Misses see the background.
  // Scratch space lives as long as the thread: allocating it per tile made page faults (which
  // serialise threads in the kernel) the renderer's main cost.
  thread_local std::vector<int> misses;
  misses.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (gen.rays[i].hit.geomID == RTC_INVALID_GEOMETRY_ID) misses.push_back(static_cast<int>(i));
  if (!misses.empty()) {
    thread_local std::vector<Vec3f> sky;
    sky.assign(misses.size(), description.background.color);
    if (texture::Evaluator* evaluator = shaders.sky()) {
      const std::size_t m = misses.size();
      thread_local std::vector<float> planes;
      planes.assign(9 * m, 0.0f);
      for (std::size_t k = 0; k < m; ++k) {
        const std::size_t ray = static_cast<std::size_t>(misses[k]);
        const Vec3f d = normalize(ray_direction(gen.rays[ray]));
        for (int c = 0; c < 3; ++c) planes[static_cast<std::size_t>(c) * m + k] = d[c];
        const Sample& film = samples[static_cast<std::size_t>(gen.sample[ray])];
        planes[7 * m + k] = film.x;
        planes[8 * m + k] = frame_height - film.y;
      }
      vm::ShadingBatch batch;
      batch.count = m;
      for (int c = 0; c < 3; ++c) batch.P[c] = batch.I[c] = planes.data() + static_cast<std::size_t>(c) * m;
      batch.frag_coord[0] = planes.data() + 7 * m;
      batch.frag_coord[1] = planes.data() + 8 * m;
      vm::OutputBatch out;
      for (int c = 0; c < 4; ++c) out.color[c] = planes.data() + static_cast<std::size_t>(3 + c) * m;
      evaluator->run(batch, out);
      for (std::size_t k = 0; k < m; ++k)
        sky[k] = vec3(planes[3 * m + k], planes[4 * m + k], planes[5 * m + k]);
    }
    for (std::size_t k = 0; k < misses.size(); ++k) {
      const int i = misses[k];
      float* v = samples[static_cast<std::size_t>(gen.sample[static_cast<std::size_t>(i)])].value;
      const Vec3f c = mul(gen.throughput[static_cast<std::size_t>(i)], sky[k]);
      for (int ch = 0; ch < 3; ++ch) v[ch] += c[ch];
    }
  }

  // Hits, one batch per object. With quads, a quad joins the batch of every object one of its
  // lanes hit; its other lanes are placed on that object's tangent plane, so that derivatives
  // stay meaningful, and their results are dropped.
  thread_local Scratch<Surface> surfaces;
  surfaces.clear();
  const std::size_t group = gen.quads ? 4 : 1;
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const PreparedObject& object = scene.objects[k];
    thread_local std::vector<int> lanes;
    thread_local std::vector<char> active;
    lanes.clear();
    active.clear();
    for (std::size_t q = 0; q < n; q += group) {
      bool any = false;
      for (std::size_t j = q; j < q + group; ++j) any = any || gen.rays[j].hit.geomID == k;
      if (!any) continue;
      for (std::size_t j = q; j < q + group; ++j) {
        lanes.push_back(static_cast<int>(j));
        active.push_back(gen.rays[j].hit.geomID == k ? 1 : 0);
      }
    }
    if (lanes.empty()) continue;
    const std::size_t m = lanes.size();
    thread_local ShadingInputs in;
    in.resize(m);
    thread_local std::vector<ObjectHit> hits;
    hits.resize(m);  // every lane's entry is written below
    for (std::size_t s = 0; s < m; ++s)
      if (active[s]) hits[s] = object_hit(object, gen.rays[static_cast<std::size_t>(lanes[s])]);
    for (std::size_t s = 0; s < m; ++s) {
      if (active[s]) continue;
      std::size_t a = s - s % group;
      while (!active[a]) ++a;
      const RTCRayHit& r = gen.rays[static_cast<std::size_t>(lanes[s])];
      hits[s] = hits[a];
      if (object.rest.empty()) {
        const Vec3f o = object.to_object.point(ray_origin(r));
        const Vec3f d = object.to_object.vector(ray_direction(r));
        const float denom = dot(d, hits[a].n);
        const float t = std::abs(denom) > 1e-12f ? dot(hits[a].p - o, hits[a].n) / denom : -1.0f;
        if (t > 0.0f) hits[s].p = o + d * t;
      }
    }
    for (std::size_t s = 0; s < m; ++s) {
      const RTCRayHit& r = gen.rays[static_cast<std::size_t>(lanes[s])];
      const Vec3f i_dir = normalize(object.identity ? ray_direction(r)
                                                    : object.to_object.vector(ray_direction(r)));
      for (int c = 0; c < 3; ++c) {
        in.at(c)[s] = hits[s].p[c];
        in.at(3 + c)[s] = hits[s].n[c];
        in.at(8 + c)[s] = i_dir[c];
      }
      in.at(6)[s] = hits[s].uv[0];
      in.at(7)[s] = hits[s].uv[1];
      // gl_FragCoord: the film sample this ray adds to (a reflection's is its camera ray's).
      const Sample& film = samples[static_cast<std::size_t>(gen.sample[static_cast<std::size_t>(lanes[s])])];
      in.at(15)[s] = film.x;
      in.at(16)[s] = frame_height - film.y;
      if (object.needs_color)
        for (int c = 0; c < 4; ++c) in.at(11 + c)[s] = hits[s].color[c];
    }
    // Outputs: colour (4), normal (3), material channels, height.
    thread_local std::vector<float> outputs;
    // Not cleared: colour and normal are written for every lane, and the other planes are read
    // only when the texture writes them.
    outputs.resize(static_cast<std::size_t>(8 + kMaterialOutputCount) * m);
    constexpr int kHeightPlane = 7 + kMaterialOutputCount;
    auto out_plane = [&](int i) { return outputs.data() + static_cast<std::size_t>(i) * m; };
    const PreparedTexture& tex = object.texture;
    const Material& material = object.source->material;
    if (texture::Evaluator* evaluator = shaders.object(k)) {
      vm::ShadingBatch batch;
      batch.count = m;
      batch.quads = gen.quads;
      for (int c = 0; c < 3; ++c) {
        batch.P[c] = in.at(c);
        batch.N[c] = in.at(3 + c);
        batch.I[c] = in.at(8 + c);
      }
      batch.uv[0] = in.at(6);
      batch.uv[1] = in.at(7);
      batch.frag_coord[0] = in.at(15);
      batch.frag_coord[1] = in.at(16);
      if (object.needs_color)
        for (int c = 0; c < 4; ++c) batch.Cd[c] = in.at(11 + c);
      thread_local std::vector<float> field_planes;
      thread_local std::vector<vm::FieldInput> field_table;
      if (!object.fields.empty() || !object.geometry_inputs.empty()) {
        thread_local std::vector<SurfaceGeometry> geometry;
        geometry.resize(object.geometry_inputs.empty() ? 0 : m);
        for (std::size_t s = 0; s < geometry.size(); ++s) {
          geometry[s] = hits[s].geometry;
          // Cylinders, boxes and regions: the distance on the tessellation at the hit's point.
          if (object.geodesic_samples) {
            const surface::CellSamples& g = *object.geodesic_samples;
            geometry[s].geodesic = g.sample(0, hits[s].p, &hits[s].n);
            if (object.needs_geodesic_dir)
              geometry[s].geodesic_dir = surface::tangent_direction(
                  vec3(g.sample(1, hits[s].p, &hits[s].n), g.sample(2, hits[s].p, &hits[s].n), g.sample(3, hits[s].p, &hits[s].n)),
                  hits[s].n);
          }
        }
        sample_fields(object, m, batch.P, batch.N, field_planes, field_table, geometry.data());
        batch.fields = field_table;
      }
      vm::OutputBatch out;
      for (int c = 0; c < 4; ++c) out.color[c] = out_plane(c);
      for (int c = 0; c < 3; ++c) out.normal[c] = out_plane(4 + c);
      for (int j = 0; j < kMaterialOutputCount; ++j)
        if (tex.has_output[j]) out.other.push_back({kMaterialOutputs[j], {out_plane(7 + j)}});
      if (tex.has_height) out.other.push_back({"height", {out_plane(kHeightPlane)}});
      evaluator->run(batch, out);
      if (tex.has_height && gen.quads) {
        float* normal[3] = {out_plane(4), out_plane(5), out_plane(6)};
        bump_from_height(in, out_plane(kHeightPlane), normal, m);
      }
    } else {
      for (std::size_t s = 0; s < m; ++s) {
        for (int c = 0; c < 3; ++c) {
          out_plane(c)[s] = material.color[c];
          out_plane(4 + c)[s] = hits[s].n[c];
        }
      }
    }
    for (std::size_t s = 0; s < m; ++s) {
      if (!active[s]) continue;
      const int lane = lanes[s];
      const RTCRayHit& r = gen.rays[static_cast<std::size_t>(lane)];
      // Worked out in locals and stored once: reading a field back right after storing it
      // stalled on store forwarding (a tenth of the shading time).
      const Vec3f dir = ray_direction(r);
      const Vec3f view = normalize(dir) * -1.0f;
      Vec3f bumped = vec3(out_plane(4)[s], out_plane(5)[s], out_plane(6)[s]);
      if (!(dot(bumped, bumped) > 0.0f)) bumped = hits[s].n;
      Vec3f shading_normal = world_normal(object, bumped);
      Vec3f geometric_normal = object.identity ? hits[s].n : world_normal(object, hits[s].n);
      if (object.triangles) {
        // The facet's own normal (for offsetting rays off the surface), on the side of the
        // shading normal whatever the file's winding.
        const Vec3f facet = normalize(vec3(r.hit.Ng_x, r.hit.Ng_y, r.hit.Ng_z));
        geometric_normal = dot(facet, geometric_normal) < 0.0f ? facet * -1.0f : facet;
      }
      const bool entering = dot(geometric_normal, view) >= 0.0f;
      if (!entering) {
        geometric_normal = geometric_normal * -1.0f;
        shading_normal = shading_normal * -1.0f;
      }
      Surface& f = surfaces.push();  // in place, as the shadow rays below
      f.lane = lane;
      f.position = ray_origin(r) + dir * r.ray.tfar;
      f.view = view;
      f.shading_normal = shading_normal;
      f.geometric_normal = geometric_normal;
      f.entering = entering;
      f.albedo = vec3(out_plane(0)[s], out_plane(1)[s], out_plane(2)[s]);
      auto channel = [&](int j, float fallback) {
        return tex.has_output[j] ? out_plane(7 + j)[s] : fallback;
      };
      f.diffuse = material.diffuse;
      f.specular = channel(0, material.specular);
      const float roughness = std::max(channel(1, material.roughness), 0.01f);
      f.exponent = std::max(1.0f, 2.0f / (roughness * roughness) - 2.0f);
      f.reflectivity = channel(2, material.reflectivity);
      f.transmission = channel(3, material.transmission);
      f.ior = channel(4, material.ior);
    }
  }

  // Lights, with one stream of shadow rays for the whole generation.
  const float eps = 1e-3f;
  thread_local Scratch<RTCRay> shadows;
  // Each lit (surface, light) pair, and its shadow ray, or kUntested for a light without shadows.
  struct LightPath {
    std::size_t surface, light, shadow;
    Vec3f to_light;
  };
  constexpr std::size_t kUntested = ~std::size_t{0};
  thread_local Scratch<LightPath> shadow_of;
  shadows.clear();
  shadow_of.clear();
  for (std::size_t si = 0; si < surfaces.size(); ++si) {
    const Surface& f = surfaces[si];
    for (std::size_t li = 0; li < description.lights.size(); ++li) {
      const Light& light = description.lights[li];
      Vec3f to_light;
      float distance = kInfinity;
      if (light.type == Light::Type::Point) {
        to_light = light.position - f.position;
        distance = length(to_light);
        to_light = to_light * (1.0f / distance);
      } else {
        to_light = normalize(light.direction) * -1.0f;
      }
      if (dot(f.shading_normal, to_light) <= 0.0f) continue;
      LightPath& path = shadow_of.push();
      path.surface = si;
      path.light = li;
      path.to_light = to_light;
      path.shadow = light.shadows ? shadows.size() : kUntested;
      if (!light.shadows) continue;
      // Written in place: a ray built on the stack and copied in stalled on store forwarding.
      RTCRay& s = shadows.push();
      const Vec3f o = f.position + f.geometric_normal * eps;
      s.org_x = o[0];
      s.org_y = o[1];
      s.org_z = o[2];
      s.tnear = 0.0f;
      s.dir_x = to_light[0];
      s.dir_y = to_light[1];
      s.dir_z = to_light[2];
      s.time = 0.0f;
      s.tfar = distance;
      s.mask = 0xffffffffu;
      s.id = 0;
      s.flags = 0;
    }
  }
  if (!shadows.empty()) {
    RTCIntersectContext shadow_context;
    rtcInitIntersectContext(&shadow_context);
    // Shadow rays of camera hits come in pixel order and all head for the same few lights:
    // coherent enough for Embree's packet traversal.
    if (gen.quads) shadow_context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    rtcOccluded1M(embree, &shadow_context, shadows.data(), static_cast<unsigned>(shadows.size()),
                  sizeof(RTCRay));
    stats.rays += static_cast<double>(shadows.size());
  }
  thread_local std::vector<Vec3f> lit;
  lit.assign(surfaces.size(), vec3(0.0f, 0.0f, 0.0f));
  for (const auto& [si, li, k, l] : shadow_of) {
    if (k != kUntested && shadows[k].tfar == -kInfinity) continue;  // occluded
    const Surface& f = surfaces[si];
    const Light& light = description.lights[li];
    const Vec3f h = normalize(l + f.view);
    const float diffuse = f.diffuse * std::max(0.0f, dot(f.shading_normal, l));
    const float highlight =
        f.specular * std::pow(std::max(0.0f, dot(f.shading_normal, h)), f.exponent);
    lit[si] = lit[si] + mul(light.color * light.intensity, f.albedo * diffuse + vec3(1, 1, 1) * highlight);
  }

  // Add what each surface sends back, and spawn reflection and refraction rays.
  for (std::size_t si = 0; si < surfaces.size(); ++si) {
    const Surface& f = surfaces[si];
    const std::size_t lane = static_cast<std::size_t>(f.lane);
    const int sample_index = gen.sample[lane];
    Sample& sample = samples[static_cast<std::size_t>(sample_index)];
    const Vec3f weight = gen.throughput[lane];
    const float cos_i = std::clamp(dot(f.shading_normal, f.view), 0.0f, 1.0f);
    // A transmissive share t splits by Fresnel into reflection t F and refraction t (1 - F);
    // the rest, 1 - t, is a plain mirror of weight `reflectivity`. So kr + kt never passes 1.
    float kr = f.reflectivity, kt = f.transmission;
    if (kt > 0.0f) {
      const float eta = f.entering ? 1.0f / f.ior : f.ior;
      const float reflectance = fresnel(std::max(cos_i, 1e-4f), eta);
      kr = kt * reflectance + std::max(kr, 0.0f) * (1.0f - kt);
      kt = kt * (1.0f - reflectance);
    }
    const float local = std::max(0.0f, 1.0f - f.transmission);
    const Vec3f radiance = (f.albedo * (description.settings.ambient * f.diffuse) + lit[si]) * local;
    const Vec3f c = mul(weight, radiance);
    for (int ch = 0; ch < 3; ++ch) sample.value[ch] += c[ch];
    if (gen.depth == 0) {
      const RTCRayHit& r = gen.rays[lane];
      for (int ch = 0; ch < 3; ++ch) {
        sample.value[3 + ch] = f.shading_normal[ch];
        sample.value[7 + ch] = f.albedo[ch];
      }
      sample.value[6] = r.ray.tfar * length(ray_direction(r));
    }
    if (gen.depth + 1 > description.settings.max_depth) continue;
    const Vec3f d = f.view * -1.0f;
    if (kr > 1e-4f) {
      const Vec3f reflected = d - f.shading_normal * (2.0f * dot(d, f.shading_normal));
      next.add(f.position + f.geometric_normal * eps, reflected, 0.0f, sample_index,
               weight * kr);
    }
    if (kt > 1e-4f) {
      const float eta = f.entering ? 1.0f / f.ior : f.ior;
      const float sin_t2 = eta * eta * (1.0f - cos_i * cos_i);
      if (sin_t2 < 1.0f) {
        const float cos_t = std::sqrt(1.0f - sin_t2);
        const Vec3f refracted = d * eta + f.shading_normal * (eta * cos_i - cos_t);
        next.add(f.position - f.geometric_normal * eps, refracted, 0.0f, sample_index,
                 mul(weight, f.albedo) * kt);
      }
    }
  }
}

}  // namespace proctex::render::detail
