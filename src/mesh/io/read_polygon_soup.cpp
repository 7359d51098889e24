#include "memshell/mesh/io/read_polygon_soup.h"

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cstdint>
#include <map>
#include <sstream>

#include "memshell/core/error.h"
#include "memshell/mesh/io/file_extension.h"

namespace memshell::mesh::io {

namespace {


[[noreturn]] void out_of_range(const std::string& path, std::size_t face, long long index,
                               std::size_t vertices, std::size_t line) {
  std::ostringstream os;
  os << "vertex index " << index << " is out of range (the file has " << vertices << " vertices";
  if (line > 0) os << "; line " << line;
  os << ")";
  throw MeshError(os.str(), path, "face " + std::to_string(face));
}

// assimp's number parser (fast_atof) accumulates the integer part of a coordinate in a
// 64-bit integer and returns 0 when it overflows: 120000000000000000000000000000.0 (1.2e29
// written without an exponent) would silently become 0. Such a coordinate is refused,
// naming the line; written with an exponent it is read right.
void check_obj_coordinates(const std::string& path, const std::string& line, std::size_t line_no,
                           std::size_t vertex) {
  std::istringstream is(line.substr(2));
  std::string token;
  for (int k = 0; k < 3 && is >> token; ++k) {
    std::size_t i = (token[0] == '-' || token[0] == '+') ? 1 : 0;
    std::size_t digits = 0;
    while (i < token.size() && std::isdigit(static_cast<unsigned char>(token[i]))) ++i, ++digits;
    if (digits > 19)
      throw MeshError("coordinate '" + token + "' has " + std::to_string(digits) +
                          " digits before the decimal point, more than the reader holds (19); "
                          "write it with an exponent, e.g. 1.2e29 (line " +
                          std::to_string(line_no) + ")",
                      path, "vertex " + std::to_string(vertex));
  }
}

// assimp's OBJ reader stops at an out-of-range index with a message that names no face,
// and its OFF reader silently replaces such an index by the last vertex. These light
// text scans name the face before assimp reads the file.

void prescan_obj(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::size_t vertices = 0;
  while (std::getline(in, line))
    if (line.size() > 2 && line[0] == 'v' && (line[1] == ' ' || line[1] == '\t')) ++vertices;
  in.clear();
  in.seekg(0);
  std::size_t line_no = 0, face = 0, seen_vertices = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.size() > 2 && line[0] == 'v' && (line[1] == ' ' || line[1] == '\t')) {
      check_obj_coordinates(path, line, line_no, seen_vertices);
      ++seen_vertices;
    }
    if (line.size() < 2 || line[0] != 'f' || (line[1] != ' ' && line[1] != '\t')) continue;
    std::istringstream is(line.substr(2));
    std::string token;
    while (is >> token) {
      long long i = 0;
      try {
        i = std::stoll(token.substr(0, token.find('/')));
      } catch (const std::exception&) {
        throw MeshError("cannot parse vertex index '" + token + "' (line " +
                            std::to_string(line_no) + ")",
                        path, "face " + std::to_string(face));
      }
      // Negative indices count back from the last vertex defined so far (OBJ spec).
      const long long resolved = i < 0 ? static_cast<long long>(seen_vertices) + i : i - 1;
      if (i == 0 || resolved < 0 || resolved >= static_cast<long long>(vertices))
        out_of_range(path, face, i, vertices, line_no);
    }
    ++face;
  }
}

/// Next non-empty, non-comment line of an OFF file, split into tokens.
bool off_tokens(std::istream& in, std::vector<std::string>& tokens, std::size_t& line_no) {
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream is(line);
    tokens.clear();
    for (std::string t; is >> t;) tokens.push_back(t);
    if (!tokens.empty()) return true;
  }
  return false;
}

/// The next line of an OFF body as assimp's reader splits them: a line ends at \n, \r, \f or
/// \0 and runs of line ends are skipped (empty lines do not count), but a line of blanks or
/// a comment (which assimp blanks out) does count: it is read as a vertex or a face.
/// Starts at the line end before the line (line_no counts the \n passed).
bool off_body_line(std::istream& in, std::string& line, std::size_t& line_no) {
  auto is_end = [](int c) { return c == '\n' || c == '\r' || c == '\f' || c == '\0'; };
  int c = 0;
  while ((c = in.peek()) != EOF && is_end(c)) {
    if (in.get() == '\n') ++line_no;
  }
  if (c == EOF) return false;
  line.clear();
  while ((c = in.peek()) != EOF && !is_end(c)) line += static_cast<char>(in.get());
  return true;
}

// assimp's OFF reader counts the lines of the body its own way (above), takes the first
// word "OFF" with a suffix as a count, eats a third count for the edges, and skips faces of
// 0 or more than 9 corners; where its count of lines and ours differ it reads past its
// arrays (a segmentation fault, found by the fuzz target mesh_off). So only the plain
// layout is let through: "OFF", three counts, then one line per vertex and per face.
void prescan_off(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> tok;
  std::size_t line_no = 0;
  if (!off_tokens(in, tok, line_no)) throw InputError("file holds no OFF header", path);
  if (tok[0].find("OFF") == std::string::npos) throw InputError("missing 'OFF' header", path, "", 1);
  if (tok[0] != "OFF")
    throw InputError("the header must be the word OFF, not '" + tok[0] + "'", path, "",
                     static_cast<int>(line_no));
  if (tok.size() == 1 && !off_tokens(in, tok, line_no))
    throw InputError("missing vertex and face counts", path, "", static_cast<int>(line_no));
  const std::size_t first = tok[0] == "OFF" ? 1 : 0;
  std::size_t nv = 0, nf = 0;
  try {
    if (tok.size() != first + 3) throw std::invalid_argument("count");
    nv = std::stoull(tok.at(first));
    nf = std::stoull(tok.at(first + 1));
    (void)std::stoull(tok.at(first + 2));
    if (tok[first][0] == '-' || tok[first + 1][0] == '-') throw std::invalid_argument("sign");
  } catch (const std::exception&) {
    throw InputError("cannot read the counts: the line needs three numbers (vertices, faces, "
                     "edges)",
                     path, "", static_cast<int>(line_no));
  }
  std::string line;
  auto next = [&](const std::string& element, std::size_t k, std::size_t of, const char* what) {
    if (!off_body_line(in, line, line_no))
      throw MeshError("the file ends after " + std::to_string(k) + " of the " + std::to_string(of) +
                          " " + what + " it declares",
                      path, element);
    std::istringstream is(line);
    tok.clear();
    for (std::string t; is >> t;) tok.push_back(t);
    if (tok.empty() || tok[0][0] == '#')
      throw MeshError("a blank or comment line among the " + std::string(what) +
                          " (line " + std::to_string(line_no) + "); the OFF reader would read it "
                          "as one",
                      path, element);
  };
  // Blank and comment lines before the first vertex are passed over (as the reader does).
  while (in.peek() != EOF) {
    const auto at = in.tellg();
    std::string l;
    if (!std::getline(in, l)) break;
    const auto t = l.find_first_not_of(" \t\r\f");
    if (t != std::string::npos && l[t] != '#') {
      in.seekg(at - std::streamoff(1));  // the line end before it: off_body_line starts there
      break;
    }
    ++line_no;
  }
  for (std::size_t v = 0; v < nv; ++v) next("vertex " + std::to_string(v), v, nv, "vertices");
  for (std::size_t f = 0; f < nf; ++f) {
    const std::string element = "face " + std::to_string(f);
    next(element, f, nf, "faces");
    long long n = 0;
    // The reader reads these as unsigned digits ("+2" is 0 to it, so the face is skipped).
    auto digits = [](const std::string& t) {
      return std::all_of(t.begin(), t.end(), [](unsigned char ch) { return std::isdigit(ch); });
    };
    try {
      if (!digits(tok[0])) throw std::invalid_argument("count");
      n = std::stoll(tok[0]);
      for (long long k = 1; k <= n && k < static_cast<long long>(tok.size()); ++k) {
        const long long i = std::stoll(tok[k]);
        if (i < 0 || i >= static_cast<long long>(nv)) out_of_range(path, f, i, nv, line_no);
        if (!digits(tok[k])) throw std::invalid_argument("index");
      }
    } catch (const std::logic_error&) {
      throw MeshError("cannot parse the face (line " + std::to_string(line_no) + ")", path, element);
    }
    if (n < 0 || static_cast<long long>(tok.size()) < n + 1)
      throw MeshError("face lists fewer vertex indices than it declares (line " +
                          std::to_string(line_no) + ")",
                      path, element);
    if (n == 0)
      throw MeshError("face declares no vertices (line " + std::to_string(line_no) + ")", path,
                      element);
    if (n > 9)
      throw MeshError("face has " + std::to_string(n) +
                          " corners, more than the OFF reader takes (9); triangulate the file "
                          "(line " + std::to_string(line_no) + ")",
                      path, element);
  }
}

std::size_t ply_type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

// assimp's PLY reader trusts the element counts of the header: a header announcing 1e9
// vertices in a small file makes it allocate and loop for minutes, and a truncated binary
// body is read as garbage indices. Check the counts against the size of the body first.
void prescan_ply(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line, format;
  struct Element {
    std::string name;
    unsigned long long count = 0;
    std::size_t min_bytes = 0;  // per element in binary files (list items not counted)
    std::size_t properties = 0;
  };
  std::vector<Element> elements;
  bool ended = false, magic = false;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_no == 1) {
      std::string first = line;
      std::transform(first.begin(), first.end(), first.begin(),
                     [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
      magic = first.rfind("ply", 0) == 0;  // assimp takes "pLy" and "ply..." too
    }
    std::istringstream is(line);
    std::string word;
    is >> word;
    if (word == "format") {
      is >> format;
    } else if (word == "element") {
      Element e;
      if (!(is >> e.name >> e.count))
        throw InputError("cannot read the element declaration '" + line + "'", path, "", line_no);
      elements.push_back(e);
    } else if (word == "property" && !elements.empty()) {
      std::string type, item;
      is >> type;
      const bool list = type == "list";
      if (list) is >> type >> item;  // the count type; items are not counted here
      // An unknown type is 0 bytes to the size check below and not read by assimp either
      // (1e9 vertices of one such property made it loop for half a minute; mesh_ply).
      for (const std::string& t : list ? std::vector<std::string>{type, item}
                                       : std::vector<std::string>{type})
        if (ply_type_size(t) == 0)
          throw InputError("unknown property type '" + t.substr(0, 40) + "'", path, "", line_no);
      elements.back().min_bytes += ply_type_size(type);
      ++elements.back().properties;
    } else if (word == "end_header") {
      ended = true;
      break;
    }
  }
  // assimp's reader loops without end, or reads past its buffer, on a header that never
  // ends (found by the fuzz target mesh_ply); a file that does not start with "ply" is left
  // to assimp to refuse.
  if (!ended && magic)
    throw InputError("the PLY header has no 'end_header' line (" + std::to_string(line_no) +
                         " lines read)",
                     path, "", line_no);
  if (!ended) return;
  // assimp loops once per declared element even when it has no property to read (1e9
  // vertices without properties hung it; fuzz target mesh_ply), and a second declaration
  // of an element is not what it reads either.
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const Element& e = elements[i];
    for (std::size_t j = 0; j < i; ++j)
      if (elements[j].name == e.name)
        throw InputError("element '" + e.name + "' is declared twice in the header", path);
    if (e.count > 0 && e.properties == 0)
      throw InputError("element '" + e.name + "' declares " + std::to_string(e.count) +
                           " entries but no property", path);
  }
  if (format == "ascii") {
    unsigned long long needed = 0, lines = 0;
    for (const Element& e : elements) needed += e.count;
    while (lines < needed && std::getline(in, line))
      if (line.find_first_not_of(" \t\r") != std::string::npos) ++lines;
    if (lines < needed) {
      unsigned long long before = 0;
      for (const Element& e : elements) {
        if (lines < before + e.count)
          throw MeshError("the file ends after " + std::to_string(lines - before) + " of the " +
                              std::to_string(e.count) + " " + e.name + " elements it declares",
                          path, e.name + " " + std::to_string(lines - before));
        before += e.count;
      }
    }
    return;
  }
  const auto body_start = static_cast<unsigned long long>(in.tellg());
  const auto size = static_cast<unsigned long long>(std::filesystem::file_size(path));
  unsigned long long needed = 0;
  for (const Element& e : elements) {
    if (e.min_bytes > 0 && e.count > size) needed = size + 1;  // avoids overflow below
    else needed += e.count * e.min_bytes;
  }
  if (size < body_start || size - body_start < needed) {
    std::ostringstream os;
    os << "the file is truncated: its header declares";
    for (std::size_t i = 0; i < elements.size(); ++i)
      os << (i ? "," : "") << ' ' << elements[i].count << ' ' << elements[i].name;
    os << " elements, needing at least " << needed << " bytes of data, but it holds "
       << (size > body_start ? size - body_start : 0);
    throw MeshError(os.str(), path);
  }
}

// assimp tells a binary STL from an ASCII one by its size (84 + 50 n bytes for the n
// triangles its header declares); a binary file whose count does not match is refused with
// "Failed to determine STL storage representation", naming neither the count nor the size.
// assimp's ASCII STL reader throws at a vertex or normal that is not three numbers, with
// its parser's message (naming no line) and leaking the meshes it had built so far. So
// those lines are checked here first, naming the line and the facet.
// Likewise at a facet of other than three vertices (it throws when the next facet begins).
void prescan_stl_ascii(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::size_t line_no = 0, facet = 0, corners = 0, facet_line = 0;
  auto complete = [&] {
    if (facet > 0 && corners != 3)
      throw MeshError("the facet has " + std::to_string(corners) + " vertices, not 3 (line " +
                          std::to_string(facet_line) + ")",
                      path, "facet " + std::to_string(facet - 1));
  };
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream is(line);
    std::string keyword;
    if (!(is >> keyword)) continue;
    static const char* const words[] = {"solid", "facet", "outer", "vertex", "endloop",
                                         "endfacet", "endsolid"};
    if (std::find(std::begin(words), std::end(words), keyword) == std::end(words))
      throw MeshError("unexpected '" + keyword.substr(0, 40) + "' (line " + std::to_string(line_no) +
                          "): an ASCII STL holds solid, facet normal, outer loop, vertex, endloop, "
                          "endfacet and endsolid lines",
                      path, "facet " + std::to_string(facet == 0 ? 0 : facet - 1));
    if (keyword == "facet" || keyword == "endsolid") complete();
    if (keyword == "facet") {
      ++facet;
      corners = 0;
      facet_line = line_no;
      std::string normal;
      if (!(is >> normal)) continue;  // assimp reads a bare "facet" as a zero normal
      if (normal != "normal")
        throw MeshError("'facet' must be followed by 'normal', not '" + normal.substr(0, 40) +
                            "' (line " + std::to_string(line_no) + ")",
                        path, "facet " + std::to_string(facet - 1));
    } else if (keyword == "vertex") {
      ++corners;
    } else {
      continue;
    }
    const std::string what = keyword == "vertex" ? "a vertex" : "a facet normal";
    for (int k = 0; k < 3; ++k) {
      std::string token;
      char* end = nullptr;
      if (!(is >> token) || (std::strtod(token.c_str(), &end), end != token.c_str() + token.size()))
        throw MeshError(what + " needs three numbers" +
                            (token.empty() ? std::string() : ", not '" + token + "'") +
                            " (line " + std::to_string(line_no) + ")",
                        path, "facet " + std::to_string(facet == 0 ? 0 : facet - 1));
      std::size_t i = (token[0] == '-' || token[0] == '+') ? 1 : 0, digits = 0;
      while (i < token.size() && std::isdigit(static_cast<unsigned char>(token[i]))) ++i, ++digits;
      if (digits > 19)  // the OBJ reader's limit (check_obj_coordinates): the same parser
        throw MeshError("number '" + token + "' has more than 19 digits before the decimal "
                            "point; write it with an exponent (line " + std::to_string(line_no) + ")",
                        path, "facet " + std::to_string(facet == 0 ? 0 : facet - 1));
    }
  }
  complete();
}

void prescan_stl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[512] = {};
  in.read(head, sizeof head);
  const auto got = static_cast<std::size_t>(in.gcount());
  std::size_t i = 0;
  while (i < got && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  bool text = got >= i + 5 && std::string(head + i, 5) == "solid";
  for (std::size_t k = 0; text && k < got; ++k)
    text = head[k] != '\0';
  if (text) return prescan_stl_ascii(path);
  const auto size = static_cast<unsigned long long>(std::filesystem::file_size(path));
  if (size < 84)
    throw MeshError("the file has " + std::to_string(size) +
                        " bytes, fewer than the 84-byte header of a binary STL (and it does not "
                        "start with 'solid' as an ASCII STL does)",
                    path, "header");
  std::uint32_t count = 0;
  for (int b = 3; b >= 0; --b) count = count << 8 | static_cast<unsigned char>(head[80 + b]);
  const unsigned long long expected = 84ULL + 50ULL * count;
  if (size != expected)
    throw MeshError("the binary STL header declares " + std::to_string(count) +
                        " triangles (84 + 50 x " + std::to_string(count) + " = " +
                        std::to_string(expected) + " bytes), but the file holds " +
                        std::to_string(size) + " bytes (" + std::to_string((size - 84) / 50) +
                        " whole triangles)",
                    path, "triangle count");
}

std::string material_name(const aiScene* scene, const aiMesh* mesh) {
  if (mesh->mMaterialIndex >= scene->mNumMaterials) return {};
  aiString name;
  if (scene->mMaterials[mesh->mMaterialIndex]->Get(AI_MATKEY_NAME, name) != AI_SUCCESS) return {};
  return name.C_Str();
}

}  // namespace

bool is_readable_mesh_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".stl" || ext == ".obj" || ext == ".ply" || ext == ".off";
}

PolygonSoup read_polygon_soup(const std::string& path) {
  namespace fs = std::filesystem;
  if (!is_readable_mesh_extension(path))
    throw InputError("unknown mesh format '" + lower_extension(path) +
                         "' (expected .stl, .obj, .ply or .off)",
                     path);
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError("is a directory, not a mesh file", path);
  if (!fs::is_regular_file(path, ec))
    throw InputError(fs::exists(path, ec) ? "is not a regular file" : "no such file", path);
  if (fs::file_size(path, ec) == 0) throw InputError("file is empty", path);
  if (!std::ifstream(path)) throw InputError("cannot open the file for reading", path);

  const std::string ext = lower_extension(path);
  if (ext == ".obj") prescan_obj(path);
  if (ext == ".off") prescan_off(path);
  if (ext == ".ply") prescan_ply(path);
  if (ext == ".stl") prescan_stl(path);

  // No post-processing flags: assimp must not weld, triangulate or drop anything that we
  // have to report ourselves.
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFile(path, 0);
  } catch (const std::exception& e) {
    throw InputError(std::string("cannot read the mesh: ") + e.what(), path);
  }
  if (!scene) throw InputError(std::string("cannot read the mesh: ") + importer.GetErrorString(), path);
  if (scene->mNumMeshes == 0) throw InputError("the file holds no mesh", path);

  PolygonSoup soup;
  soup.source = path;
  // Groups: OBJ names its meshes after "g"/"o" (assimp splits them further by material);
  // otherwise the material name. assimp's defaults are no group.
  std::map<std::string, int> group_of;
  std::vector<int> mesh_group(scene->mNumMeshes, -1);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    std::string name = mesh->mName.C_Str();
    if (name == "defaultobject") name.clear();
    if (name.empty()) name = material_name(scene, mesh);
    if (name == AI_DEFAULT_MATERIAL_NAME) name.clear();
    if (ext != ".obj" || name.empty()) continue;
    mesh_group[m] = group_of.emplace(name, static_cast<int>(group_of.size())).first->second;
  }
  const bool grouped = !group_of.empty();
  if (grouped) {
    soup.group_names.resize(group_of.size());
    for (const auto& [name, g] : group_of) soup.group_names[g] = name;
    // Faces outside any named group get a group of their own (OBJ default group).
    for (int& g : mesh_group)
      if (g < 0) {
        const int d = group_of.emplace("default", static_cast<int>(group_of.size())).first->second;
        if (d == static_cast<int>(soup.group_names.size())) soup.group_names.push_back("default");
        g = d;
      }
  }

  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const std::size_t offset = soup.points.size();
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      soup.points.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      // OBJ "l" and "p" statements are lines and points, not parts of the surface.
      if (ext == ".obj" && face.mNumIndices < 3) {
        ++soup.ignored_primitives;
        continue;
      }
      std::vector<std::int64_t> poly(face.mNumIndices);
      for (unsigned k = 0; k < face.mNumIndices; ++k) {
        const std::int64_t i = face.mIndices[k];
        if (i >= static_cast<std::int64_t>(mesh->mNumVertices))
          out_of_range(path, soup.polygons.size(), i, mesh->mNumVertices, 0);
        poly[k] = i + static_cast<std::int64_t>(offset);
      }
      soup.polygons.push_back(std::move(poly));
      if (grouped) soup.polygon_group.push_back(mesh_group[m]);
    }
  }
  return soup;
}

}  // namespace memshell::mesh::io
