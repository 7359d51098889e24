#include "memshell/mesh/generator_spec.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <sstream>

#include "memshell/core/error.h"
#include "memshell/mesh/generator_face_count.h"
#include "memshell/mesh/generators.h"
#include "memshell/mesh/random_sphere.h"

namespace memshell::mesh {
namespace {

/// Keys each generator takes, besides the common perturbations.
const std::map<std::string, std::set<std::string>>& generator_keys() {
  static const std::map<std::string, std::set<std::string>> keys = {
      {"icosphere", {"R", "level"}},
      {"cube_sphere", {"R", "n"}},
      {"torus", {"R", "r", "n", "m"}},
      {"tube", {"R", "L", "h"}},
      {"disk", {"R", "h", "h_outer", "regular_rims"}},
      {"annulus", {"r", "R", "h", "h_outer", "regular_rims"}},
      {"random_sphere", {"R", "n", "separation"}},
  };
  return keys;
}

const std::set<std::string> common_keys = {"jitter", "flips", "seed"};

std::string name_of(const std::string& text) { return text.substr(0, text.find(':')); }

}  // namespace

bool is_generator_spec(const std::string& text) {
  return generator_keys().count(name_of(text)) > 0;
}

GeneratorSpec parse_generator_spec(const std::string& text) {
  GeneratorSpec spec;
  spec.text = text;
  spec.name = name_of(text);
  const auto known = generator_keys().find(spec.name);
  if (known == generator_keys().end()) {
    throw InputError("unknown mesh generator '" + spec.name +
                         "' (icosphere, cube_sphere, torus, tube, disk, annulus, random_sphere)",
                     text, spec.name);
  }
  const auto colon = text.find(':');
  if (colon == std::string::npos) return spec;
  std::stringstream ss(text.substr(colon + 1));
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos) {
      throw InputError("generator option '" + item + "' is not key=value", text, item);
    }
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    if (!known->second.count(key) && !common_keys.count(key)) {
      throw InputError("unknown option '" + key + "' for generator " + spec.name, text, key);
    }
    if (spec.options.count(key)) throw InputError("option '" + key + "' given twice", text, key);
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != value.size() || !std::isfinite(v)) {
      throw InputError("generator option '" + key + "' needs a number, got '" + value + "'", text,
                       key);
    }
    spec.options[key] = v;
  }
  return spec;
}

TriangleMesh generate_mesh(const GeneratorSpec& spec) {
  auto get = [&](const std::string& key, double fallback) {
    const auto it = spec.options.find(key);
    return it == spec.options.end() ? fallback : it->second;
  };
  auto positive = [&](const std::string& key, double fallback) {
    const double v = get(key, fallback);
    if (!(v > 0)) throw InputError("generator option '" + key + "' must be > 0", spec.text, key);
    return v;
  };
  auto integer = [&](const std::string& key, double fallback, int lo, int hi) {
    const double v = get(key, fallback);
    if (v != std::floor(v) || v < lo || v > hi) {
      throw InputError("generator option '" + key + "' must be an integer in [" +
                           std::to_string(lo) + ", " + std::to_string(hi) + "]",
                       spec.text, key);
    }
    return static_cast<int>(v);
  };
  // h_outer (disk, annulus): edge length at the outer rim of a graded mesh; absent: uniform.
  auto graded_outer = [&](double width) {
    if (!spec.options.count("h_outer")) return 0.0;
    const double h1 = positive("h_outer", 0.0);
    const double h = get("h", 0.1);
    if (h1 > width)
      throw InputError("h_outer must be at most the width of the surface", spec.text, "h_outer");
    if (std::abs(h1 - h) > max_edge_length_grading * width)
      throw InputError("h_outer grades too fast: |h_outer - h| must be <= " +
                           std::to_string(max_edge_length_grading) + " x width",
                       spec.text, "h_outer");
    return h1;
  };
  const double jitter = get("jitter", 0.0);
  if (!(jitter >= 0 && jitter < 0.5)) {
    throw InputError("generator option 'jitter' must be in [0, 0.5)", spec.text, "jitter");
  }
  const double flips = get("flips", 0.0);
  if (!(flips >= 0 && flips <= 1)) {
    throw InputError("generator option 'flips' must be in [0, 1]", spec.text, "flips");
  }
  const auto seed = static_cast<std::uint64_t>(integer("seed", 1, 0, 2000000000));
  TriangleMesh out;
  bool sphere = false;
  const std::string& name = spec.name;
  if (name == "icosphere") {
    out = icosphere(positive("R", 1.0), integer("level", 3, 0, 8));
    sphere = true;
  } else if (name == "cube_sphere") {
    out = cube_sphere(positive("R", 1.0), integer("n", 8, 1, 1000));
    sphere = true;
  } else if (name == "torus") {
    const double R = positive("R", std::sqrt(2.0)), r = positive("r", 1.0);
    if (!(R > r)) throw InputError("torus needs R > r", spec.text, "R");
    out = torus(R, r, integer("n", 32, 3, 100000), integer("m", 16, 3, 100000));
  } else if (name == "tube") {
    out = tube(positive("R", 1.0), positive("L", 4.0), positive("h", 0.25));
  } else if (name == "disk") {
    const double R = positive("R", 1.0), h = positive("h", 0.1);
    if (h > R) throw InputError("disk needs h <= R", spec.text, "h");
    out = disk(R, h, graded_outer(R), integer("regular_rims", 0, 0, 1) == 1);
  } else if (name == "annulus") {
    const double r = positive("r", 0.5), R = positive("R", 1.0), h = positive("h", 0.1);
    if (!(r < R)) throw InputError("annulus needs r < R", spec.text, "r");
    if (h > R - r) throw InputError("annulus needs h <= R - r", spec.text, "h");
    out = annulus(r, R, h, graded_outer(R - r), integer("regular_rims", 0, 0, 1) == 1);
  } else if (name == "random_sphere") {
    const double separation = get("separation", 0.0);
    if (!(separation >= 0 && separation <= 0.7)) {
      throw InputError("generator option 'separation' must be in [0, 0.7]", spec.text,
                       "separation");
    }
    out =
        random_delaunay_sphere(positive("R", 1.0), integer("n", 500, 4, 1000000), seed, separation);
    sphere = true;
  } else {
    throw InputError("unknown mesh generator '" + name + "'", spec.text, name);
  }
  distort_mesh(out, flips, jitter, seed, sphere ? JitterMode::keep_radius : JitterMode::tangential);
  out.source = spec.text;
  return out;
}

double predicted_face_count(const GeneratorSpec& spec, std::string* size_key) {
  auto get = [&](const std::string& key, double fallback) {
    const auto it = spec.options.find(key);
    return it == spec.options.end() ? fallback : it->second;
  };
  // Integer options are clamped to an int only for the formula; generate_mesh range-checks.
  auto count = [&](const std::string& key, double fallback) {
    return static_cast<int>(std::clamp(get(key, fallback), 0.0, 1e9));
  };
  std::string key = "h";
  double faces = 0;
  const std::string& n = spec.name;
  const double h = get("h", n == "tube" ? 0.25 : 0.1), h_outer = get("h_outer", 0.0);
  if (h_outer > 0 && h_outer < h) key = "h_outer";
  if (n == "icosphere") {
    key = "level";
    faces = icosphere_face_count(std::min(count("level", 3), 40));
  } else if (n == "cube_sphere") {
    key = "n";
    faces = cube_sphere_face_count(count("n", 8));
  } else if (n == "torus") {
    key = get("n", 32) >= get("m", 16) ? "n" : "m";
    faces = torus_face_count(count("n", 32), count("m", 16));
  } else if (n == "tube") {
    faces = tube_face_count(get("R", 1.0), get("L", 4.0), h);
  } else if (n == "disk") {
    faces = disk_face_count(get("R", 1.0), h, h_outer);
  } else if (n == "annulus") {
    faces = annulus_face_count(get("r", 0.5), get("R", 1.0), h, h_outer);
  } else if (n == "random_sphere") {
    key = "n";
    faces = 2.0 * get("n", 500) - 4.0;
  }
  if (size_key) *size_key = key;
  return faces;
}

TriangleMesh generate_mesh(const std::string& spec) {
  return generate_mesh(parse_generator_spec(spec));
}

}  // namespace memshell::mesh
