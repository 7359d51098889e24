#pragma once
// Generator specs: a short text that names a generated mesh instead of a mesh file, so
// that `memshell energy` and `memshell mesh info` (and studies) run on generated meshes:
//   icosphere:R=1,level=3            cube_sphere:R=1,n=8
//   torus:R=1.414,r=1,n=32,m=16      tube:R=1,L=4,h=0.2
//   disk:R=1,h=0.1                   annulus:r=0.5,R=1,h=0.1
//   disk:R=1,h=0.05,h_outer=0.2      annulus:r=0.5,R=1,h=0.05,h_outer=0.2  (graded)
//   random_sphere:R=1,n=500,separation=0.5
// plus, on any of them, the perturbations jitter=A (fraction of the local shortest edge;
// spheres keep their radius), flips=F (fraction of interior edges) and seed=S. Lengths
// are in nm. Every key is optional (defaults as in generate_mesh below).

#include <map>
#include <string>

#include "memshell/mesh/triangle_mesh.h"

namespace memshell::mesh {

/// A parsed spec: generator name and its numeric options.
struct GeneratorSpec {
  std::string name;                       ///< one of generator_names()
  std::map<std::string, double> options;  ///< key -> value, as written
  std::string text;                       ///< the spec as given (for messages)
};

/// True if the text before the first ':' (or the whole text) names a generator.
bool is_generator_spec(const std::string& text);

/// Parses "name:key=value,key=value". Throws InputError (file = the spec, key = the
/// offending key or item) for an unknown generator, an item that is not key=value, a
/// value that is not a number, a key the generator does not take, or a key given twice.
GeneratorSpec parse_generator_spec(const std::string& text);

/// Builds the mesh of a parsed spec (mesh.source = spec.text). Defaults:
/// icosphere R=1 level=3; cube_sphere R=1 n=8; torus R=sqrt(2) r=1 n=32 m=16;
/// tube R=1 L=4 h=0.25; disk R=1 h=0.1; annulus r=0.5 R=1 h=0.1;
/// random_sphere R=1 n=500 separation=0; jitter=0 flips=0 seed=1.
/// Throws InputError (key named) for out-of-range values (e.g. level=-1, n=2).
TriangleMesh generate_mesh(const GeneratorSpec& spec);

/// Faces generate_mesh(spec) will produce, predicted from the options alone
/// (generator_face_count.h; +inf for options generate_mesh rejects), and the option that
/// sets the size (level, n, h, ...), written to `size_key` if not null.
double predicted_face_count(const GeneratorSpec& spec, std::string* size_key = nullptr);

/// parse_generator_spec + generate_mesh.
TriangleMesh generate_mesh(const std::string& spec);

}  // namespace memshell::mesh
