#include "proctex/render/scene_file.h"

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <span>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "proctex/base/error.h"

namespace proctex::render {
namespace {

namespace fs = std::filesystem;

// A word in the file and the value it stands for (light types, filters, deformations).
template <class T>
struct Named {
  std::string_view name;
  T value;
};

constexpr Named<Light::Type> kLightTypes[] = {{"point", Light::Type::Point},
                                              {"directional", Light::Type::Directional}};
constexpr Named<Settings::Filter> kFilters[] = {{"box", Settings::Filter::Box},
                                                {"gaussian", Settings::Filter::Gaussian},
                                                {"mitchell", Settings::Filter::Mitchell}};
constexpr Named<Settings::ToneMap> kToneMaps[] = {{"clamp", Settings::ToneMap::Clamp},
                                                   {"reinhard", Settings::ToneMap::Reinhard}};
constexpr Named<int> kPlaneAxes[] = {{"x", 0}, {"y", 1}, {"z", 2}};
constexpr Named<Deformation::Kind> kDeformations[] = {{"twist", Deformation::Kind::Twist},
                                                      {"bend", Deformation::Kind::Bend},
                                                      {"taper", Deformation::Kind::Taper}};

// One row per shape: its name in the file, its kind, and the object keys that set its
// parameters; a shape key an object's shape does not take is an error, not silently ignored.
struct ShapeInfo {
  std::string_view name;
  Shape::Kind kind;
  std::array<std::string_view, 2> parameters;  // unused entries are empty
};
constexpr ShapeInfo kShapes[] = {
    {"sphere", Shape::Kind::Sphere, {"radius"}},
    {"torus", Shape::Kind::Torus, {"radius", "minor_radius"}},
    {"plane", Shape::Kind::Plane, {"size", "axis"}},
    {"box", Shape::Kind::Box, {"half_size"}},
    {"cylinder", Shape::Kind::Cylinder, {"radius", "height"}},
    {"lathe", Shape::Kind::Lathe, {"profile"}},
    {"vase", Shape::Kind::Lathe, {}},  // an empty profile: the renderer's built-in vase
    {"mesh", Shape::Kind::Mesh, {"file"}},
};
constexpr std::string_view kShapeParameters[] = {"radius", "minor_radius", "height", "half_size",
                                                 "size",   "axis",         "profile", "file"};

constexpr std::string_view kTopKeys[] = {"camera", "settings", "background", "lights", "objects"};
constexpr std::string_view kCameraKeys[] = {"position", "look_at", "up", "fov"};
constexpr std::string_view kSettingsKeys[] = {"width",   "height",   "size",    "spp",     "filter",
                                              "max_depth", "ambient", "exposure", "tone_map"};
constexpr std::string_view kBackgroundKeys[] = {"color", "texture", "parameters"};
constexpr std::string_view kLightKeys[] = {"type",  "position",  "direction",
                                           "color", "intensity", "shadows"};
constexpr std::string_view kObjectKeys[] = {
    "name", "shape",     "radius", "minor_radius", "height",  "half_size",  "size",     "axis",
    "profile", "file", "translate", "rotate", "scale", "texture", "parameters", "textures", "material",
    "deform", "fields", "curvature_scale", "geodesic_from"};
constexpr std::string_view kMaterialKeys[] = {
    "diffuse", "specular", "roughness", "reflectivity", "transmission", "ior", "color"};
constexpr std::string_view kDeformKeys[] = {"type", "amount"};

// The numbers a value may take, for range checks and their messages.
struct Interval {
  double low, high;
  bool low_open, high_open;
};
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr Interval kAnyNumber{-kInfinity, kInfinity, false, false};
constexpr Interval kPositive{0.0, kInfinity, true, false};
constexpr Interval kNonNegative{0.0, kInfinity, false, false};
constexpr Interval kUnit{0.0, 1.0, false, false};
constexpr Interval kFieldOfView{0.0, 180.0, true, true};
constexpr Interval kRoughness{0.0, 1.0, true, false};
constexpr Interval kImageSide{1, 16384, false, false};
constexpr Interval kSamplesPerAxis{1, 256, false, false};
constexpr Interval kMaxDepth{0, 64, false, false};

bool contains(const Interval& range, double v) {
  return (range.low_open ? v > range.low : v >= range.low) &&
         (range.high_open ? v < range.high : v <= range.high);
}

// The shortest text that reads back as the same double: 0.3 prints as "0.3", 1.0 as "1".
std::string format_number(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

std::string describe(const Interval& range) {
  if (range.high == kInfinity)
    return std::string(range.low_open ? "> " : ">= ") + format_number(range.low);
  return std::string("in ") + (range.low_open ? "(" : "[") + format_number(range.low) + ", " +
         format_number(range.high) + (range.high_open ? ")" : "]");
}

std::string_view type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time:
      return "a date or time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

template <class Names>
std::string join_names(const Names& names) {
  std::string text;
  for (const auto& entry : names) {
    if (!text.empty()) text += ", ";
    if constexpr (std::is_convertible_v<decltype(entry), std::string_view>)
      text += entry;
    else
      text += entry.name;
  }
  return text;
}

std::string join_key(std::string_view prefix, std::string_view name) {
  return prefix.empty() ? std::string(name) : std::string(prefix) + "." + std::string(name);
}
std::string index_key(std::string_view prefix, std::size_t index) {
  return std::string(prefix) + "[" + std::to_string(index) + "]";
}

bool is_identifier(std::string_view name) {
  const auto letter = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  };
  if (name.empty() || !letter(name[0])) return false;
  return std::all_of(name.begin(), name.end(),
                     [&](char c) { return letter(c) || (c >= '0' && c <= '9'); });
}

// Turns a parsed TOML document into a Scene, checking every key and value on the way. Each
// check names the file, the line and column toml++ recorded, and the key's path in the scene.
class SceneReader {
 public:
  SceneReader(std::string file_name, fs::path directory)
      : file_name_(std::move(file_name)), directory_(std::move(directory)) {}

  // "FILE:LINE:COL: KEY", as errors begin.
  std::string origin(const toml::source_position& where, std::string_view key) const {
    return file_name_ + ":" + std::to_string(where.line) + ":" + std::to_string(where.column) +
           ": " + std::string(key);
  }
  [[noreturn]] void fail(const toml::source_position& where, std::string_view key,
                         std::string_view what) const {
    throw UserError(origin(where, key) + ": " + std::string(what));
  }
  [[noreturn]] void fail(const toml::node& node, std::string_view key,
                         std::string_view what) const {
    fail(node.source().begin, key, what);
  }

  Scene read(const toml::table& root) const {
    check_keys(root, "", kTopKeys);
    Scene scene;
    if (const toml::node* node = root.get("camera"))
      scene.camera = read_camera(read_table(*node, "camera"));
    if (const toml::node* node = root.get("settings"))
      scene.settings = read_settings(read_table(*node, "settings"));
    if (const toml::node* node = root.get("background"))
      scene.background = read_background(read_table(*node, "background"));
    if (const toml::node* node = root.get("lights")) {
      const toml::array& lights = read_array_of_tables(*node, "lights");
      for (std::size_t i = 0; i < lights.size(); ++i) {
        const std::string key = index_key("lights", i);
        scene.lights.push_back(read_light(read_table(lights[i], key), key));
      }
    } else {
      scene.lights.push_back(Light{});  // no [[lights]] at all: the default light
    }
    const toml::node* objects_node = root.get("objects");
    if (!objects_node)
      fail(root.source().begin, "objects",
           "missing: a scene needs at least one object ([[objects]] with a shape)");
    const toml::array& objects = read_array_of_tables(*objects_node, "objects");
    if (objects.empty()) fail(*objects_node, "objects", "empty: a scene needs at least one object");
    for (std::size_t i = 0; i < objects.size(); ++i) {
      const std::string key = index_key("objects", i);
      const toml::table& table = read_table(objects[i], key);
      Object object = read_object(table, key);
      for (std::size_t j = 0; j < i; ++j)
        if (!object.name.empty() && scene.objects[j].name == object.name)
          fail(*table.get("name"), key + ".name",
               "'" + object.name + "' is also the name of " + index_key("objects", j));
      scene.objects.push_back(std::move(object));
    }
    return scene;
  }

 private:
  // --- Values of one type ----------------------------------------------------------------------

  const toml::table& read_table(const toml::node& node, const std::string& key) const {
    if (const toml::table* table = node.as_table()) return *table;
    fail(node, key, std::string("expected a table, got ") + std::string(type_name(node)));
  }

  const toml::array& read_array_of_tables(const toml::node& node, const std::string& key) const {
    if (const toml::array* array = node.as_array()) return *array;
    fail(node, key,
         "expected an array of tables ([[" + key + "]]), got " + std::string(type_name(node)));
  }

  // The first unknown key in file order (a table iterates alphabetically), with the known ones.
  void check_keys(const toml::table& table, std::string_view prefix,
                  std::span<const std::string_view> known) const {
    const toml::key* first_unknown = nullptr;
    for (const auto& [key, value] : table) {
      if (std::find(known.begin(), known.end(), key.str()) != known.end()) continue;
      if (!first_unknown || key.source().begin < first_unknown->source().begin)
        first_unknown = &key;
    }
    if (first_unknown)
      fail(first_unknown->source().begin, join_key(prefix, first_unknown->str()),
           "unknown key (known: " + join_names(known) + ")");
  }

  double read_number(const toml::node& node, const std::string& key, const Interval& range) const {
    double value = 0.0;
    if (const auto* integer = node.as_integer())
      value = static_cast<double>(integer->get());
    else if (const auto* floating = node.as_floating_point())
      value = floating->get();
    else
      fail(node, key, "expected a number, got " + std::string(type_name(node)));
    if (!std::isfinite(value)) fail(node, key, "expected a finite number");
    if (!contains(range, value))
      fail(node, key, "must be " + describe(range) + " (got " + format_number(value) + ")");
    return value;
  }

  float read_float(const toml::node& node, const std::string& key,
                   const Interval& range = kAnyNumber) const {
    const double value = read_number(node, key, range);
    if (std::abs(value) > std::numeric_limits<float>::max())
      fail(node, key, "too large (got " + format_number(value) + ")");
    return static_cast<float>(value);
  }

  int read_int(const toml::node& node, const std::string& key, const Interval& range) const {
    const auto* integer = node.as_integer();
    if (!integer) fail(node, key, "expected an integer, got " + std::string(type_name(node)));
    const auto value = static_cast<double>(integer->get());
    if (!contains(range, value))
      fail(node, key,
           "must be " + describe(range) + " (got " + std::to_string(integer->get()) + ")");
    return static_cast<int>(integer->get());
  }

  bool read_bool(const toml::node& node, const std::string& key) const {
    if (const auto* boolean = node.as_boolean()) return boolean->get();
    fail(node, key, "expected true or false, got " + std::string(type_name(node)));
  }

  std::string read_string(const toml::node& node, const std::string& key) const {
    if (const auto* string = node.as_string()) return string->get();
    fail(node, key, "expected a string, got " + std::string(type_name(node)));
  }

  Vec3f read_vec3(const toml::node& node, const std::string& key,
                  const Interval& range = kAnyNumber) const {
    const toml::array* array = node.as_array();
    if (!array || array->size() != 3)
      fail(node, key,
           "expected an array of 3 numbers, got " +
               (array ? std::to_string(array->size()) + " element(s)"
                      : std::string(type_name(node))));
    Vec3f v;
    for (std::size_t i = 0; i < 3; ++i)
      v[static_cast<int>(i)] = read_float((*array)[i], index_key(key, i), range);
    return v;
  }

  // One of `rows` (each with a .name), by the string at `node`.
  template <class Rows>
  const auto& read_choice(const toml::node& node, const std::string& key, const Rows& rows,
                          std::string_view what) const {
    const std::string name = read_string(node, key);
    for (const auto& row : rows)
      if (row.name == name) return row;
    fail(node, key,
         "unknown " + std::string(what) + " '" + name + "' (known: " + join_names(rows) + ")");
  }

  // A file the scene refers to: relative names are relative to the scene file's directory.
  std::string read_file(const toml::node& node, const std::string& key) const {
    return existing_file(node, key, read_string(node, key));
  }
  std::string existing_file(const toml::node& node, const std::string& key, const std::string& name) const {
    if (name.empty()) fail(node, key, "expected a file name, got an empty string");
    const fs::path given(name);
    const fs::path resolved = (given.is_absolute() ? given : directory_ / given).lexically_normal();
    std::error_code error;
    const fs::file_status status = fs::status(resolved, error);
    if (!fs::exists(status)) fail(node, key, "file not found: '" + resolved.string() + "'");
    if (fs::is_directory(status))
      fail(node, key, "'" + resolved.string() + "' is a directory, not a file");
    return resolved.string();
  }

  // Where `name` is in `table`, or the table itself when the key is absent.
  static toml::source_position where(const toml::table& table, std::string_view name) {
    const toml::node* node = table.get(name);
    return (node ? node->source() : table.source()).begin;
  }
  static const toml::key& key_of(const toml::table& table, std::string_view name) {
    return table.find(name)->first;
  }

  // Sets `field` from table[name] when the key is there; otherwise the field keeps its default.
  void read_optional(const toml::table& table, std::string_view prefix, std::string_view name,
                     float& field, const Interval& range = kAnyNumber) const {
    if (const toml::node* node = table.get(name))
      field = read_float(*node, join_key(prefix, name), range);
  }
  void read_optional(const toml::table& table, std::string_view prefix, std::string_view name,
                     int& field, const Interval& range) const {
    if (const toml::node* node = table.get(name))
      field = read_int(*node, join_key(prefix, name), range);
  }
  void read_optional(const toml::table& table, std::string_view prefix, std::string_view name,
                     Vec3f& field, const Interval& range = kAnyNumber) const {
    if (const toml::node* node = table.get(name))
      field = read_vec3(*node, join_key(prefix, name), range);
  }
  void read_optional(const toml::table& table, std::string_view prefix, std::string_view name,
                     bool& field) const {
    if (const toml::node* node = table.get(name)) field = read_bool(*node, join_key(prefix, name));
  }

  // --- Sections ----------------------------------------------------------------------------------

  Camera read_camera(const toml::table& table) const {
    check_keys(table, "camera", kCameraKeys);
    Camera camera;
    read_optional(table, "camera", "position", camera.position);
    read_optional(table, "camera", "look_at", camera.look_at);
    read_optional(table, "camera", "up", camera.up);
    read_optional(table, "camera", "fov", camera.fov_degrees, kFieldOfView);
    const Vec3f view = camera.look_at - camera.position;
    if (length(view) == 0.0f)
      fail(where(table, table.contains("look_at") ? "look_at" : "position"), "camera.look_at",
           "equals camera.position: the camera has no direction to look in");
    if (length(cross(view, camera.up)) <= 1e-6f * length(view) * length(camera.up))
      fail(where(table, "up"), "camera.up",
           "zero or parallel to the view direction (look_at - position): give another up");
    return camera;
  }

  Settings read_settings(const toml::table& table) const {
    check_keys(table, "settings", kSettingsKeys);
    Settings settings;
    if (const toml::node* node = table.get("size")) {
      if (table.contains("width") || table.contains("height"))
        fail(*node, "settings.size", "give either size or width and height, not both");
      const toml::array* array = node->as_array();
      if (!array || array->size() != 2)
        fail(*node, "settings.size", "expected an array of 2 integers [width, height]");
      settings.width = read_int((*array)[0], "settings.size[0]", kImageSide);
      settings.height = read_int((*array)[1], "settings.size[1]", kImageSide);
    }
    read_optional(table, "settings", "width", settings.width, kImageSide);
    read_optional(table, "settings", "height", settings.height, kImageSide);
    read_optional(table, "settings", "spp", settings.spp, kSamplesPerAxis);
    if (const toml::node* node = table.get("filter"))
      settings.filter = read_choice(*node, "settings.filter", kFilters, "filter").value;
    read_optional(table, "settings", "max_depth", settings.max_depth, kMaxDepth);
    read_optional(table, "settings", "ambient", settings.ambient, kNonNegative);
    read_optional(table, "settings", "exposure", settings.exposure);
    if (const toml::node* node = table.get("tone_map"))
      settings.tone_map = read_choice(*node, "settings.tone_map", kToneMaps, "tone map").value;
    return settings;
  }

  Background read_background(const toml::table& table) const {
    check_keys(table, "background", kBackgroundKeys);
    Background background;
    read_optional(table, "background", "color", background.color, kNonNegative);
    if (const toml::node* node = table.get("texture")) {
      if (table.contains("color"))
        fail(key_of(table, "texture").source().begin, "background.texture",
             "give either color or texture, not both");
      background.texture = read_file(*node, "background.texture");
    }
    if (const toml::node* node = table.get("parameters")) {
      if (background.texture.empty())
        fail(key_of(table, "parameters").source().begin, "background.parameters",
             "set the uniforms of a texture, but the background has no texture");
      read_parameters(read_table(*node, "background.parameters"), "background.parameters",
                      background.parameters, background.parameter_origins);
    }
    return background;
  }

  Light read_light(const toml::table& table, const std::string& prefix) const {
    check_keys(table, prefix, kLightKeys);
    Light light;
    if (const toml::node* node = table.get("type"))
      light.type = read_choice(*node, prefix + ".type", kLightTypes, "light type").value;
    const bool point = light.type == Light::Type::Point;
    if (point && table.contains("direction"))
      fail(key_of(table, "direction").source().begin, prefix + ".direction",
           "a point light has no direction (it takes position)");
    if (!point && table.contains("position"))
      fail(key_of(table, "position").source().begin, prefix + ".position",
           "a directional light has no position (it takes direction)");
    read_optional(table, prefix, "position", light.position);
    read_optional(table, prefix, "direction", light.direction);
    if (length(light.direction) == 0.0f)
      fail(where(table, "direction"), prefix + ".direction", "must not be zero");
    read_optional(table, prefix, "color", light.color, kNonNegative);
    read_optional(table, prefix, "intensity", light.intensity, kNonNegative);
    read_optional(table, prefix, "shadows", light.shadows);
    return light;
  }

  Object read_object(const toml::table& table, const std::string& prefix) const {
    check_keys(table, prefix, kObjectKeys);
    Object object;
    if (const toml::node* node = table.get("name"))
      object.name = read_string(*node, prefix + ".name");
    const toml::node* shape_node = table.get("shape");
    if (!shape_node)
      fail(table.source().begin, prefix + ".shape",
           "missing: every object needs a shape (known: " + join_names(kShapes) + ")");
    object.shape =
        read_shape(table, prefix, read_choice(*shape_node, prefix + ".shape", kShapes, "shape"));
    object.transform = read_transform(table, prefix);
    if (const toml::node* node = table.get("texture"))
      object.texture = read_file(*node, prefix + ".texture");
    if (const toml::node* node = table.get("parameters")) {
      if (object.texture.empty())
        fail(key_of(table, "parameters").source().begin, prefix + ".parameters",
             "set the uniforms of a texture, but the object has no texture");
      read_parameters(read_table(*node, prefix + ".parameters"), prefix + ".parameters",
                      object.parameters, object.parameter_origins);
    }
    if (const toml::node* node = table.get("textures")) {
      if (object.texture.empty())
        fail(key_of(table, "textures").source().begin, prefix + ".textures",
             "binds the images of a texture, but the object has no texture");
      read_textures(read_table(*node, prefix + ".textures"), prefix + ".textures", object.parameters,
                    object.parameter_origins);
    }
    if (const toml::node* node = table.get("material"))
      object.material =
          read_material(read_table(*node, prefix + ".material"), prefix + ".material");
    if (const toml::node* node = table.get("deform"))
      object.deformation =
          read_deformation(read_table(*node, prefix + ".deform"), prefix + ".deform");
    if (const toml::node* node = table.get("fields")) {
      if (object.texture.empty())
        fail(key_of(table, "fields").source().begin, prefix + ".fields",
             "give surface fields to a texture, but the object has no texture");
      object.fields = read_fields(read_table(*node, prefix + ".fields"), prefix + ".fields");
    }
    read_optional(table, prefix, "curvature_scale", object.curvature_scale, kNonNegative);
    if (const toml::node* node = table.get("geodesic_from")) {
      const std::string key = prefix + ".geodesic_from";
      const toml::array* sources = node->as_array();
      if (!sources || sources->empty() || sources->size() > 10000)
        fail(*node, key, "expected an array of points [[x, y, z], ...] and region textures \"REGION.ptl\", 1 to 10000 of them");
      for (std::size_t i = 0; i < sources->size(); ++i) {
        const toml::node& source = (*sources)[i];
        if (source.is_string())
          object.geodesic_regions.push_back(read_file(source, index_key(key, i)));
        else
          object.geodesic_sources.push_back(read_vec3(source, index_key(key, i)));
      }
    }
    return object;
  }

  // PROPERTY, or PROPERTY,PROPERTY,... for a vector field.
  static bool is_property_list(const std::string& text) {
    std::size_t start = 0;
    for (;;) {
      const auto comma = text.find(',', start);
      if (!is_identifier(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start)))
        return false;
      if (comma == std::string::npos) return true;
      start = comma + 1;
    }
  }

  // INPUT = "CELLS.ply" (the property named INPUT; `color` for a vector field is the vertex
  // colour) or "CELLS.ply:PROPERTY" or "CELLS.ply:A,B,C".
  std::vector<FieldSource> read_fields(const toml::table& table, const std::string& prefix) const {
    std::vector<FieldSource> fields;
    for (const auto& [name, value] : table) {
      const std::string key = join_key(prefix, name.str());
      if (!is_identifier(name.str()))
        fail(name.source().begin, key, "not a field input name (letters, digits and _, not starting with a digit)");
      FieldSource field;
      field.input = std::string(name.str());
      std::string text = read_string(value, key);
      const auto colon = text.rfind(':');
      field.property = field.input;
      if (colon != std::string::npos && colon + 1 < text.size() && is_property_list(text.substr(colon + 1))) {
        field.property = text.substr(colon + 1);
        text = text.substr(0, colon);
      }
      field.path = existing_file(value, key, text);
      field.origin = origin(value.source().begin, key);
      fields.push_back(std::move(field));
    }
    std::sort(fields.begin(), fields.end(), [](const FieldSource& a, const FieldSource& b) { return a.origin < b.origin; });
    return fields;
  }

  Shape read_shape(const toml::table& table, const std::string& prefix,
                   const ShapeInfo& info) const {
    const auto takes = [&](std::string_view key) {
      return std::find(info.parameters.begin(), info.parameters.end(), key) !=
             info.parameters.end();
    };
    for (std::string_view key : kShapeParameters) {
      if (!table.contains(key) || takes(key)) continue;
      std::string taken;
      for (std::string_view parameter : info.parameters)
        if (!parameter.empty()) taken += (taken.empty() ? "" : ", ") + std::string(parameter);
      fail(key_of(table, key).source().begin, join_key(prefix, key),
           "not a parameter of shape '" + std::string(info.name) + "' (it takes " +
               (taken.empty() ? "none" : taken) + ")");
    }
    Shape shape;
    shape.kind = info.kind;
    read_optional(table, prefix, "radius", shape.radius, kPositive);
    read_optional(table, prefix, "minor_radius", shape.minor_radius, kPositive);
    read_optional(table, prefix, "height", shape.height, kPositive);
    read_optional(table, prefix, "half_size", shape.half_size, kPositive);
    read_optional(table, prefix, "size", shape.plane_size, kNonNegative);
    if (const toml::node* node = table.get("axis"))
      shape.plane_axis = read_choice(*node, prefix + ".axis", kPlaneAxes, "axis").value;
    if (const toml::node* node = table.get("profile"))
      shape.profile = read_profile(*node, prefix + ".profile");
    if (const toml::node* node = table.get("file")) {
      shape.mesh_path = read_file(*node, prefix + ".file");
      shape.mesh_origin = origin(node->source().begin, prefix + ".file");
    }
    if (info.name == "lathe" && !table.contains("profile"))
      fail(table.source().begin, prefix + ".profile",
           "missing: a lathe needs profile = [[r, y], ...] (shape = \"vase\" is the built-in one)");
    if (info.kind == Shape::Kind::Mesh && !table.contains("file"))
      fail(table.source().begin, prefix + ".file", "missing: a mesh needs file = \"NAME.obj\"");
    return shape;
  }

  std::vector<Vec2f> read_profile(const toml::node& node, const std::string& key) const {
    const toml::array* array = node.as_array();
    if (!array || array->size() < 2)
      fail(node, key, "expected an array of at least 2 points [[r, y], ...]");
    std::vector<Vec2f> profile;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const std::string point_key = index_key(key, i);
      const toml::node& point_node = (*array)[i];
      const toml::array* pair = point_node.as_array();
      if (!pair || pair->size() != 2) fail(point_node, point_key, "expected a point [r, y]");
      Vec2f point;
      point[0] = read_float((*pair)[0], point_key + "[0]", kNonNegative);
      point[1] = read_float((*pair)[1], point_key + "[1]");
      // As lathe.h requires: a segment of two equal points has no direction, hence no normal.
      if (!profile.empty() && point == profile.back())
        fail(point_node, point_key, "the same as the point before it");
      profile.push_back(point);
    }
    return profile;
  }

  // Scale, then rotate (about x, then y, then z), then translate.
  Affine read_transform(const toml::table& table, const std::string& prefix) const {
    Affine scale, rotate, translate;
    if (const toml::node* node = table.get("scale")) {
      const std::string key = prefix + ".scale";
      Vec3f factors;
      if (node->is_array()) {
        factors = read_vec3(*node, key);
      } else if (node->is_number()) {
        const float s = read_float(*node, key);
        factors = vec3(s, s, s);
      } else {
        fail(*node, key,
             "expected a number or an array of 3 numbers, got " + std::string(type_name(*node)));
      }
      if (factors[0] == 0.0f || factors[1] == 0.0f || factors[2] == 0.0f)
        fail(*node, key, "must not be zero: it would flatten the object");
      scale = Affine::scale(factors);
    }
    if (const toml::node* node = table.get("rotate")) {
      const Vec3f degrees = read_vec3(*node, prefix + ".rotate");
      rotate = Affine::rotate(vec3(0, 0, 1), degrees[2]) *
               Affine::rotate(vec3(0, 1, 0), degrees[1]) *
               Affine::rotate(vec3(1, 0, 0), degrees[0]);
    }
    if (const toml::node* node = table.get("translate"))
      translate = Affine::translate(read_vec3(*node, prefix + ".translate"));
    return translate * rotate * scale;
  }

  // "NAME=VALUE" settings in file order, VALUE as `--set` takes it: "0.3" or "1,0.3,0.2", into
  // `parameters`, with where each was written in `origins`.
  void read_parameters(const toml::table& table, const std::string& prefix,
                       std::vector<std::string>& parameters, std::vector<std::string>& origins) const {
    struct Setting {
      toml::source_position where;
      std::string text, key;
    };
    std::vector<Setting> settings;
    for (const auto& [name, value] : table) {
      const std::string key = join_key(prefix, name.str());
      if (!is_identifier(name.str()))
        fail(name.source().begin, key,
             "not a uniform name (letters, digits and _, not starting with a digit)");
      const auto component = [&](const toml::node& node, const std::string& component_key) {
        if (const auto* integer = node.as_integer()) return std::to_string(integer->get());
        if (const auto* boolean = node.as_boolean()) return std::string(boolean->get() ? "1" : "0");
        return format_number(read_number(node, component_key, kAnyNumber));
      };
      std::string text = std::string(name.str()) + "=";
      if (const toml::array* array = value.as_array()) {
        if (array->empty())
          fail(value, key, "expected a number or an array of numbers, got an empty array");
        for (std::size_t i = 0; i < array->size(); ++i)
          text += (i ? "," : "") + component((*array)[i], index_key(key, i));
      } else if (value.is_number() || value.is_boolean()) {
        text += component(value, key);
      } else {
        fail(value, key,
             "expected a number or an array of numbers, got " + std::string(type_name(value)));
      }
      settings.push_back({name.source().begin, std::move(text), key});
    }
    std::sort(settings.begin(), settings.end(),
              [](const Setting& a, const Setting& b) { return a.where < b.where; });
    for (Setting& setting : settings) {
      parameters.push_back(std::move(setting.text));
      origins.push_back(origin(setting.where, setting.key));
    }
  }

  // [objects.textures]: NAME = "IMAGE" or "IMAGE:repeat|clamp|mirror" for each sampler2D of the
  // texture, the image relative to the scene file; as "NAME=IMAGE" settings like --set's.
  void read_textures(const toml::table& table, const std::string& prefix, std::vector<std::string>& parameters,
                     std::vector<std::string>& origins) const {
    for (const auto& [name, value] : table) {
      const std::string key = join_key(prefix, name.str());
      if (!is_identifier(name.str())) fail(name.source().begin, key, "not a sampler name");
      std::string file = read_string(value, key), wrap;
      if (const std::size_t colon = file.rfind(':'); colon != std::string::npos) {
        const std::string suffix = file.substr(colon + 1);
        if (suffix == "repeat" || suffix == "clamp" || suffix == "mirror") wrap = ":" + suffix, file.resize(colon);
      }
      parameters.push_back(std::string(name.str()) + "=" + existing_file(value, key, file) + wrap);
      origins.push_back(origin(name.source().begin, key));
    }
  }

  Material read_material(const toml::table& table, const std::string& prefix) const {
    check_keys(table, prefix, kMaterialKeys);
    Material material;
    read_optional(table, prefix, "diffuse", material.diffuse, kNonNegative);
    read_optional(table, prefix, "specular", material.specular, kNonNegative);
    read_optional(table, prefix, "roughness", material.roughness, kRoughness);
    read_optional(table, prefix, "reflectivity", material.reflectivity, kUnit);
    read_optional(table, prefix, "transmission", material.transmission, kUnit);
    read_optional(table, prefix, "ior", material.ior, kPositive);
    read_optional(table, prefix, "color", material.color, kNonNegative);
    return material;
  }

  Deformation read_deformation(const toml::table& table, const std::string& prefix) const {
    check_keys(table, prefix, kDeformKeys);
    Deformation deformation;
    const toml::node* type = table.get("type");
    if (!type)
      fail(table.source().begin, prefix + ".type",
           "missing: a deformation needs a type (known: " + join_names(kDeformations) + ")");
    deformation.kind = read_choice(*type, prefix + ".type", kDeformations, "deformation").value;
    read_optional(table, prefix, "amount", deformation.amount);
    return deformation;
  }

  std::string file_name_;
  fs::path directory_;
};

}  // namespace

Scene parse_scene(std::string_view text, const std::filesystem::path& path) {
  const std::string file_name = path.string();
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(file_name));
  } catch (const toml::parse_error& error) {
    const toml::source_position where = error.source().begin;
    throw UserError(file_name + ":" + std::to_string(where.line) + ":" +
                    std::to_string(where.column) +
                    ": syntax error: " + std::string(error.description()));
  }
  return SceneReader(file_name, path.parent_path()).read(root);
}

Scene load_scene(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw UserError(path.string() + ": cannot read: it is a directory, not a scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path.string() + ": cannot open: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw UserError(path.string() + ": cannot read: " + std::strerror(errno));
  return parse_scene(text.str(), path);
}

}  // namespace proctex::render
