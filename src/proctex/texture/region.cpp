#include "proctex/texture/region.h"

#include "proctex/base/error.h"
#include "proctex/texture/points.h"
#include "proctex/texture/texture.h"

namespace proctex::texture {

namespace {

std::vector<bool> one_region(const std::string& path, const std::vector<Vec3f>& points,
                             const std::vector<Vec3f>& normals, int threads) {
  const CompileResult compiled = Texture::load(path);
  if (!compiled.texture) throw UserError(path + ": the region texture does not compile:\n" + compiled.formatted());
  const Texture& texture = *compiled.texture;
  const std::vector<std::string> fields = texture.field_inputs();
  if (!fields.empty())
    throw UserError(path + ": a region texture is given by P and N only, but it reads the surface input '" +
                    fields.front() + "'");
  PointOptions options;
  options.threads = threads;
  options.normals.reserve(normals.size());
  for (const Vec3f& n : normals) options.normals.push_back({n[0], n[1], n[2]});
  std::vector<std::array<float, 3>> at;
  at.reserve(points.size());
  for (const Vec3f& p : points) at.push_back({p[0], p[1], p[2]});
  const vm::ParameterValues parameters(texture.executable());
  const std::vector<std::array<float, 4>> colors = evaluate_points(texture, parameters, at, options);
  std::vector<bool> inside(points.size());
  for (std::size_t i = 0; i < colors.size(); ++i)
    inside[i] = 0.2126f * colors[i][0] + 0.7152f * colors[i][1] + 0.0722f * colors[i][2] > 0.5f;
  return inside;
}

}  // namespace

std::vector<bool> texture_region(const std::vector<std::string>& paths, const std::vector<Vec3f>& points,
                                 const std::vector<Vec3f>& normals, int threads) {
  if (paths.empty()) return {};
  std::vector<bool> inside(points.size(), false);
  for (const std::string& path : paths) {
    const std::vector<bool> marked = one_region(path, points, normals, threads);
    for (std::size_t i = 0; i < inside.size(); ++i) inside[i] = inside[i] || marked[i];
  }
  return inside;
}

}  // namespace proctex::texture
