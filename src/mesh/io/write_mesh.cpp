#include "memshell/mesh/io/write_mesh.h"

#include <assimp/Exporter.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <charconv>
#include <string>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <memory>

#include "memshell/core/error.h"
#include "memshell/mesh/io/file_extension.h"

namespace memshell::mesh::io {

namespace {

/// Shortest text that reads back to the same double.
void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// OBJ is written here rather than by assimp's exporter: that one writes one vertex per face
// corner (a re-read must weld them back, with a tolerance) and rounds positions to float.
// This writes each vertex once, in full double precision, and a "g" line per group.
std::string obj_text(const TriangleMesh& mesh, const std::vector<std::vector<std::size_t>>& group_faces,
                     const std::vector<std::string>& names, bool grouped) {
  std::string out = "# memshell\n";
  out.reserve(64 * (mesh.vertex_count() + mesh.face_count()));
  for (const Eigen::Vector3d& p : mesh.positions) {
    out += "v ";
    append_number(out, p.x());
    out += ' ';
    append_number(out, p.y());
    out += ' ';
    append_number(out, p.z());
    out += '\n';
  }
  for (std::size_t g = 0; g < group_faces.size(); ++g) {
    if (grouped) out += "g " + names[g] + "\n";
    for (std::size_t f : group_faces[g]) {
      const Face& face = mesh.faces.raw()[f];
      out += "f " + std::to_string(face[0].index() + 1) + ' ' + std::to_string(face[1].index() + 1) +
             ' ' + std::to_string(face[2].index() + 1) + '\n';
    }
  }
  return out;
}

/// Temporary file + rename: a reader never sees a half-written mesh.
void write_atomically(const std::string& path, const char* data, std::size_t size) {
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot open the file for writing", path);
    out.write(data, static_cast<std::streamsize>(size));
    if (!out) throw InputError("writing the file failed", path);
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError("cannot move the written file into place", path);
  }
}


/// One assimp mesh holding the faces `fs` of `mesh`, with only the vertices they use.
aiMesh* make_ai_mesh(const TriangleMesh& mesh, const std::vector<std::size_t>& fs, const std::string& name,
                     unsigned material) {
  std::vector<int> local(mesh.vertex_count(), -1);
  std::vector<std::size_t> used;
  for (std::size_t f : fs)
    for (VertexId v : mesh.faces.raw()[f])
      if (local[v.index()] < 0) {
        local[v.index()] = static_cast<int>(used.size());
        used.push_back(v.index());
      }
  auto* m = new aiMesh();
  m->mName = aiString(name);
  m->mMaterialIndex = material;
  m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  m->mNumVertices = static_cast<unsigned>(used.size());
  m->mVertices = new aiVector3D[used.size()];
  for (std::size_t i = 0; i < used.size(); ++i) {
    const Eigen::Vector3d& p = mesh.positions.raw()[used[i]];
    m->mVertices[i] = aiVector3D(static_cast<ai_real>(p.x()), static_cast<ai_real>(p.y()),
                                 static_cast<ai_real>(p.z()));
  }
  m->mNumFaces = static_cast<unsigned>(fs.size());
  m->mFaces = new aiFace[fs.size()];
  for (std::size_t i = 0; i < fs.size(); ++i) {
    aiFace& face = m->mFaces[i];
    face.mNumIndices = 3;
    face.mIndices = new unsigned[3];
    for (int k = 0; k < 3; ++k) face.mIndices[k] = static_cast<unsigned>(local[mesh.faces.raw()[fs[i]][k].index()]);
  }
  return m;
}

}  // namespace

bool is_writable_mesh_extension(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".obj" || ext == ".ply" || ext == ".stl";
}

void write_mesh(const std::string& path, const TriangleMesh& mesh, MeshEncoding encoding) {
  const std::string ext = lower_extension(path);
  const bool binary = encoding == MeshEncoding::binary;
  std::string format;
  if (ext == ".obj") format = "objnomtl";
  else if (ext == ".ply") format = binary ? "plyb" : "ply";
  else if (ext == ".stl") format = binary ? "stlb" : "stl";
  else
    throw InputError("unknown output mesh format '" + ext + "' (expected .obj, .ply or .stl)", path);
  if (mesh.face_count() == 0) throw InputError("refusing to write a mesh without faces", path);

  // Groups become separate assimp meshes (one OBJ "g" each); otherwise one mesh.
  std::vector<std::vector<std::size_t>> group_faces;
  std::vector<std::string> names;
  const bool grouped = ext == ".obj" && !mesh.group_names.empty() && mesh.face_group.size() == mesh.face_count();
  if (grouped) {
    group_faces.resize(mesh.group_names.size());
    names = mesh.group_names;
    for (std::size_t f = 0; f < mesh.face_count(); ++f) {
      const int g = mesh.face_group.raw()[f];
      if (g < 0 || g >= static_cast<int>(group_faces.size())) {
        throw InputError("face " + std::to_string(f) + " has group " + std::to_string(g) +
                             " but the mesh names only " + std::to_string(group_faces.size()),
                         path);
      }
      group_faces[g].push_back(f);
    }
    for (std::size_t g = group_faces.size(); g-- > 0;)
      if (group_faces[g].empty()) {
        group_faces.erase(group_faces.begin() + g);
        names.erase(names.begin() + g);
      }
  } else {
    group_faces.emplace_back(mesh.face_count());
    for (std::size_t f = 0; f < mesh.face_count(); ++f) group_faces[0][f] = f;
    names.push_back("membrane");
  }

  if (ext == ".obj") {
    const std::string text = obj_text(mesh, group_faces, names, grouped);
    write_atomically(path, text.data(), text.size());
    return;
  }

  aiScene scene;
  scene.mNumMaterials = 1;
  scene.mMaterials = new aiMaterial*[1];
  scene.mMaterials[0] = new aiMaterial();
  const aiString material_name("membrane");
  scene.mMaterials[0]->AddProperty(&material_name, AI_MATKEY_NAME);
  scene.mNumMeshes = static_cast<unsigned>(group_faces.size());
  scene.mMeshes = new aiMesh*[scene.mNumMeshes];
  scene.mRootNode = new aiNode("root");
  auto** children = new aiNode*[scene.mNumMeshes];
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    scene.mMeshes[m] = make_ai_mesh(mesh, group_faces[m], names[m], 0);
    auto* node = new aiNode(names[m]);
    node->mParent = scene.mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{m};
    children[m] = node;
  }
  scene.mRootNode->mNumChildren = scene.mNumMeshes;
  scene.mRootNode->mChildren = children;

  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, format.c_str());
  if (!blob) throw InputError(std::string("cannot export the mesh: ") + exporter.GetErrorString(), path);

  write_atomically(path, static_cast<const char*>(blob->data), blob->size);
}

}  // namespace memshell::mesh::io
