#include "obj_io.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "decimal.h"
#include "geometry.h"

#define TINYOBJLOADER_IMPLEMENTATION
#define TINYOBJLOADER_USE_DOUBLE
#include <tiny_obj_loader.h>

namespace ddg {

InputError::InputError(std::string file_, std::size_t line_, const std::string& message_)
    : std::runtime_error(file_ + (line_ ? ":" + std::to_string(line_) : std::string()) + ": " + message_),
      file(std::move(file_)),
      line(line_),
      message(message_) {}

namespace {

// Where each vertex and face of the file is, so that errors found after parsing can name their line.
// tinyobjloader keeps no line numbers, reads "nan" or "abc" as 0 and drops faces with fewer than
// three vertices with an unlocated warning: this pass catches those before it parses. It also keeps
// the coordinates, read exactly (readShortDecimal, else strtod): tinyobjloader's own number parser is
// not correctly rounded (one or two units in the last place off), which would break exact round
// trips of %.17g output.
//
// tinyobjloader is then given only what it is needed for, the face lines, each rewritten as its
// vertices' checked absolute indices: its parsers for the other statements have undefined behaviour
// on hostile input (a `vw` joint id beyond int, found by the fuzzer).
struct LineIndex {
  std::vector<std::uint32_t> vertexLine, faceLine;  // 4 bytes a line: fresh memory is slow to touch in a browser
  std::vector<Vec3> positions;
  std::string faceText;
  std::size_t corners = 0;  // of all faces: the room their indices take
  std::size_t lines = 0;    // read so far
  std::vector<std::pair<std::size_t, std::string>> materialLibraries;
};

// Plain loops, not find_first_of: that calls memchr on the set once per character of the text.
bool isBlank(char c) { return c == ' ' || c == '\t'; }

std::string_view nextToken(std::string_view& rest) {
  std::size_t b = 0;
  while (b < rest.size() && isBlank(rest[b])) ++b;
  std::size_t e = b;
  while (e < rest.size() && !isBlank(rest[e])) ++e;
  const std::string_view token = rest.substr(b, e - b);
  rest.remove_prefix(e);
  return token;
}

double readCoordinate(std::string_view token, const std::string& name, std::size_t line, std::size_t vertex) {
  double x = 0.0;
  if (const auto fast = readShortDecimal(token)) {  // most coordinates: exact without strtod
    x = *fast;
  } else {
    char s[64];
    if (token.size() >= sizeof s)
      throw InputError(name, line, "cannot read '" + std::string(token.substr(0, 40)) + "...' as a coordinate");
    std::memcpy(s, token.data(), token.size());
    s[token.size()] = '\0';
    char* end = nullptr;
    x = std::strtod(s, &end);
    if (end == s || *end != '\0')
      throw InputError(name, line, "cannot read '" + std::string(token) + "' as a coordinate");
  }
  if (!std::isfinite(x))
    throw InputError(
        name, line,
        "vertex " + std::to_string(vertex + 1) + " has a non-finite coordinate (" + std::string(token) + ")");
  if (std::abs(x) > kMaxCoordinate)
    throw InputError(name, line,
                     "vertex " + std::to_string(vertex + 1) + " has a coordinate beyond ±1e75 (" + std::string(token) +
                         "): its products would overflow");
  return x;
}

// The vertex a face's index token names, checked, as a 1-based absolute index (relative ones resolved).
std::int64_t faceIndex(std::string_view token, const std::string& name, std::size_t line, std::size_t verticesSoFar) {
  const std::string_view s = token.substr(0, token.find('/'));
  long long i = 0;
  // from_chars: no allocation, no locale, no errno (a million-face file has millions of indices).
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), i);
  if (s.empty() || error != std::errc() || end != s.data() + s.size())
    throw InputError(name, line, "cannot read '" + std::string(token) + "' as a vertex index");
  if (i == 0) throw InputError(name, line, "vertex index 0 (OBJ indices start at 1)");
  if (i < 0 && -i > static_cast<long long>(verticesSoFar))
    throw InputError(name, line,
                     "relative index " + std::string(s) + " reaches before the first vertex (" +
                         std::to_string(verticesSoFar) + " defined so far)");
  if (i > 0x7fffffffLL) throw InputError(name, line, "vertex index " + std::string(s) + " is out of range");
  return i > 0 ? i : static_cast<long long>(verticesSoFar) + i + 1;
}

// The lines that start in [pos, stop) (the last one read to its end), into `index`; returns where
// the next line starts. A function of its own, called chunk by chunk: a browser's WebAssembly engine
// first runs code from a quick compile and switches to its optimised code only for calls made after
// that is ready, so a read of a large file in one call would run unoptimised throughout (three
// times slower in V8: node --cpu-prof of the first read of a 1M-face OBJ).
[[gnu::noinline]] std::size_t indexSomeLines(std::string_view text, std::size_t pos, std::size_t stop,
                                             const std::string& name, LineIndex& index) {
  while (pos < text.size() && pos < stop) {
    // Lines end at \n, \r\n or a lone \r, as tinyobjloader reads them. One look at each character
    // finds the end and any NUL: the three are below '\016', which few characters of a text are.
    std::size_t end = pos;
    bool binary = false;
    for (; end < text.size(); ++end) {
      const unsigned char c = static_cast<unsigned char>(text[end]);
      if (c < 14 && (c == '\n' || c == '\r')) break;
      binary |= c == 0;
    }
    std::string_view line = text.substr(pos, end - pos);
    pos = end + (end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n' ? 2 : 1);
    const std::size_t lineNumber = ++index.lines;
    if (lineNumber > UINT32_MAX) throw InputError(name, lineNumber, "more than 4294967295 lines");
    if (binary) throw InputError(name, lineNumber, "binary data (a NUL byte): this is not an OBJ text file");
    std::string_view rest = line;
    const std::string_view keyword = nextToken(rest);
    if (keyword == "v") {
      const std::size_t vertex = index.vertexLine.size();
      Vec3 p(0.0);
      int n = 0;
      for (std::string_view t = nextToken(rest); !t.empty() && n < 3; t = nextToken(rest), ++n)
        p[n] = readCoordinate(t, name, lineNumber, vertex);
      if (n < 3) throw InputError(name, lineNumber, "a vertex needs 3 coordinates, this one has " + std::to_string(n));
      index.vertexLine.push_back(std::uint32_t(lineNumber));
      index.positions.push_back(p);
    } else if (keyword == "f") {
      // The face as tinyobjloader is given it: its vertices' absolute indices only (what it would
      // otherwise read of texture and normal references, and stub vertex lines for relative indices,
      // is more text through its character-by-character reader for nothing used). Written through
      // a buffer: one append a face, not one a character.
      char buffer[160];
      std::size_t used = 0;
      buffer[used++] = 'f';
      int n = 0;
      for (std::string_view t = nextToken(rest); !t.empty(); t = nextToken(rest), ++n) {
        if (used + 24 > sizeof buffer) index.faceText.append(buffer, used), used = 0;  // a long polygon
        buffer[used++] = ' ';
        used = std::size_t(std::to_chars(buffer + used, buffer + sizeof buffer,
                                         faceIndex(t, name, lineNumber, index.vertexLine.size()))
                               .ptr -
                           buffer);
      }
      if (n < 3)
        throw InputError(name, lineNumber, "a face needs at least 3 vertices, this one has " + std::to_string(n));
      buffer[used++] = '\n';
      index.faceText.append(buffer, used);
      index.faceLine.push_back(std::uint32_t(lineNumber));
      index.corners += std::size_t(n);
    } else if (keyword == "mtllib") {
      for (std::string_view t = nextToken(rest); !t.empty(); t = nextToken(rest))
        index.materialLibraries.emplace_back(lineNumber, std::string(t));
    }
  }
  return pos;
}

// Degenerate faces are kept (they are part of the connectivity) but contribute to no normal: say so,
// for the first few by line, then how many there are in all. A face degenerate only because it is
// small (its area's square underflows) is said to be so: the cure is to scale the mesh up, not to
// mend the face.
void reportDegenerateFaces(const SurfaceMesh& mesh, const LineIndex& index, const std::string& name,
                           ObjReadReport& report) {
  constexpr std::size_t kListed = 3;
  std::size_t count = 0, small = 0;
  for (Index f = 0; f < mesh.nFaces(); ++f) {
    if (!isDegenerateFace(mesh, f)) continue;
    const std::optional<double> longest = degenerateOnlyAtItsSize(mesh, f);
    small += longest ? 1 : 0;
    if (++count > kListed) continue;
    const std::string at = name + ":" + std::to_string(index.faceLine[f]) + ": face " + std::to_string(f + 1);
    if (longest) {
      char length[32];
      std::snprintf(length, sizeof length, "%.1e", *longest);
      report.warnings.push_back(at +
                                " is degenerate only because it is small: the square of its area underflows (edges " +
                                length + " long at most; scaled up, it has a normal): it contributes to no normal");
    } else {
      report.warnings.push_back(
          at + " is degenerate (zero area, or too thin for a reliable normal): it contributes to no normal");
    }
  }
  if (count > kListed)
    report.warnings.push_back(
        name + ": " + std::to_string(count) + " degenerate faces in all" +
        (small ? ", " + std::to_string(small) + " of them only because they are small (scale the mesh up)"
               : std::string()));
}

std::string directoryOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// The material libraries named, which are not read: said, with whether the file is there.
void reportMaterialLibraries(const LineIndex& index, const std::string& name, const std::string* directory,
                             ObjReadReport& report) {
  for (const auto& [line, library] : index.materialLibraries) {
    if (!directory)
      report.warnings.push_back(name + ":" + std::to_string(line) + ": material library '" + library +
                                "' is not loaded (materials are not used)");
    else if (!std::ifstream(*directory + library))
      report.warnings.push_back(name + ":" + std::to_string(line) + ": material library '" + library +
                                "' not found (materials are not used)");
  }
}

// The faces of the index's face text, read by tinyobjloader's streaming interface: it hands over each
// face's indices as it reads them, with no per-face containers of its own (its LoadObj builds them and
// copies them into shapes: most of the read). It reads from a stream: a view over the face text, a
// megabyte of whole lines at a time, for the browser's optimised code (indexSomeLines).
// The face lines of `faces` from `pos` on, a megabyte of whole lines, into `soup`; returns where the
// next piece starts.
std::size_t readFacePiece(std::string_view text, std::size_t pos, const std::string& name, PolygonSoup& soup) {
  tinyobj::callback_t callback;
  callback.index_cb = [](void* data, tinyobj::index_t* corners, int n) {
    PolygonSoup& faces = *static_cast<PolygonSoup*>(data);
    for (int k = 0; k < n; ++k)
      faces.faceVertices.push_back(Index(corners[k].vertex_index - 1));  // absolute, checked above
    faces.faceStart.push_back(Index(faces.faceVertices.size()));
  };
  struct ViewBuffer : std::streambuf {
    ViewBuffer(std::string_view s) {
      char* p = const_cast<char*>(s.data());
      setg(p, p, p + s.size());
    }
  };
  const std::size_t lineEnd = text.find('\n', std::min(text.size() - 1, pos + (std::size_t(1) << 20)));
  const std::size_t end = lineEnd == std::string_view::npos ? text.size() : lineEnd + 1;
  ViewBuffer buffer(text.substr(pos, end - pos));
  std::istream in(&buffer);
  std::string warn, err;
  // No material reader: materials play no part in normals, and their lines were reported.
  if (!tinyobj::LoadObjWithCallback(in, callback, &soup, nullptr, &warn, &err))
    throw InputError(name, 0, err.empty() ? std::string("cannot parse the file") : err.substr(0, err.find('\n')));
  return end;
}

// A mesh error said in the file's terms: at its line, with OBJ (1-based) vertex indices, and faces by
// their lines.
InputError locatedError(const MeshError& e, const LineIndex& index, const std::string& name) {
  std::size_t line = 0;
  if (e.face >= 0 && std::size_t(e.face) < index.faceLine.size()) line = index.faceLine[e.face];
  else if (e.vertex >= 0 && std::size_t(e.vertex) < index.vertexLine.size())
    line = index.vertexLine[e.vertex];
  auto lineOf = [&](std::int64_t f) { return std::to_string(index.faceLine[std::size_t(f)]); };
  auto edge = [&] { return std::to_string(e.edgeFrom + 1) + "-" + std::to_string(e.edgeTo + 1); };
  std::string message = e.what();
  switch (e.kind) {
    case MeshError::Kind::IndexOutOfRange:
      message = "face uses vertex " + std::to_string(e.vertex + 1) + ", but there are only " +
                std::to_string(index.vertexLine.size()) + " vertices";
      break;
    case MeshError::Kind::RepeatedVertex:
      message = "the face repeats vertex " + std::to_string(e.vertex + 1);
      break;
    case MeshError::Kind::InconsistentOrientation:
      message = "this face and the face on line " + lineOf(e.faces[0]) + " run through edge " + edge() +
                " in the same direction (inconsistent orientation, or a duplicated face)";
      break;
    case MeshError::Kind::NonManifoldEdge: {
      message = "edge " + edge() + " is shared by " + std::to_string(e.facesOnEdge) + " faces (lines ";
      for (std::size_t k = 0; k < e.faces.size() && k < 4; ++k) message += (k ? ", " : "") + lineOf(e.faces[k]);
      message += e.faces.size() > 4 ? ", ...)" : ")";
      break;
    }
    default:
      break;
  }
  return InputError(name, line, message);
}

SurfaceMesh parse(std::string_view bytes, const std::string& name, const std::string* directory,
                  ObjReadReport* report) {
  ObjReader reader(bytes, name, report, directory);
  while (reader.step()) {}
  return reader.take();
}

}  // namespace

struct ObjReader::State {
  State(std::string_view b, std::string n, ObjReadReport* r, const std::string* d)
      : bytes(b), name(std::move(n)), report(r), directory(d) {}
  std::string_view bytes;
  std::string name;
  ObjReadReport* report;
  const std::string* directory;
  Stage stage = Stage::Lines;
  std::size_t pos = 0;  // in the bytes (Lines), in the face text (Faces)
  LineIndex index;
  PolygonSoup soup;
  std::optional<SurfaceMesh> mesh;
};

ObjReader::ObjReader(std::string_view bytes, std::string name, ObjReadReport* report, const std::string* directory)
    : state_(std::make_unique<State>(bytes, std::move(name), report, directory)) {
  if (bytes.size() >= 3 && std::memcmp(bytes.data(), "\xEF\xBB\xBF", 3) == 0)
    state_->bytes.remove_prefix(3);  // UTF-8 byte order mark
}
ObjReader::~ObjReader() = default;
ObjReader::ObjReader(ObjReader&&) noexcept = default;
ObjReader& ObjReader::operator=(ObjReader&&) noexcept = default;

ObjReader::Stage ObjReader::stage() const { return state_->stage; }

double ObjReader::fraction() const {
  const State& s = *state_;
  const std::size_t total = s.stage == Stage::Lines ? s.bytes.size() : s.index.faceText.size();
  return s.stage == Stage::Done ? 1.0 : s.stage == Stage::Mesh || total == 0 ? 0.0 : double(s.pos) / double(total);
}

bool ObjReader::step() {
  State& s = *state_;
  switch (s.stage) {
    case Stage::Lines:
      stepLines();
      break;
    case Stage::Faces:
      stepFaces();
      break;
    case Stage::Mesh:
      try {
        s.mesh.emplace(std::move(s.soup));
        if (s.report) reportDegenerateFaces(*s.mesh, s.index, s.name, *s.report);
      } catch (const MeshError& e) {
        throw locatedError(e, s.index, s.name);
      }
      s.stage = Stage::Done;
      break;
    case Stage::Done:
      break;
  }
  return s.stage != Stage::Done;
}

void ObjReader::stepLines() {
  State& s = *state_;
  LineIndex& index = s.index;
  const std::string_view text = s.bytes;
  if (s.pos == 0) {
    // Room for what the file can hold, so that nothing is copied while it grows: a file of L lines
    // has at most L vertices and L faces, and the face text is shorter than the file unless relative
    // indices (written out in full) make it longer, when it grows.
    const std::size_t lines = std::size_t(std::count(text.begin(), text.end(), '\n')) + 1;
    index.faceText.reserve(text.size() + lines);
    index.vertexLine.reserve(lines), index.faceLine.reserve(lines);
  }
  constexpr std::size_t kChunk = std::size_t(1) << 16, kStep = std::size_t(1) << 20;
  for (const std::size_t stop = s.pos + kStep; s.pos < text.size() && s.pos < stop;)
    s.pos = indexSomeLines(text, s.pos, s.pos + kChunk, s.name, index);
  if (s.pos < text.size()) return;
  if (s.report) reportMaterialLibraries(index, s.name, s.directory, *s.report);
  // Nothing to parse further (ten million vertices and no face end here, before a second copy).
  if (index.faceLine.empty()) throw InputError(s.name, 0, "the mesh has no faces");
  s.soup.faceVertices.reserve(index.corners), s.soup.faceStart.reserve(index.faceLine.size() + 1);
  s.stage = Stage::Faces, s.pos = 0;
}

void ObjReader::stepFaces() {
  State& s = *state_;
  s.pos = readFacePiece(s.index.faceText, s.pos, s.name, s.soup);
  if (s.pos < s.index.faceText.size()) return;
  if (s.soup.nFaces() != s.index.faceLine.size())
    throw InputError(
        s.name, 0,
        "read " + std::to_string(s.soup.nFaces()) + " faces, expected " + std::to_string(s.index.faceLine.size()));
  s.soup.positions = std::move(s.index.positions);
  std::string().swap(s.index.faceText);  // read: its memory can hold the connectivity next
  s.stage = Stage::Mesh, s.pos = 0;
}

SurfaceMesh ObjReader::take() {
  if (state_->stage != Stage::Done) throw std::logic_error("ObjReader::take before the read is done");
  return std::move(*state_->mesh);
}

SurfaceMesh readObj(const std::string& path, ObjReadReport* report) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  // A directory opens, and its end is far past any file's (ext4: 2^63 − 1): read as a file of that
  // size, it was "not enough memory".
  std::error_code unknown;  // where the type cannot be told, the read below says what is wrong
  if (std::filesystem::is_directory(path, unknown)) throw InputError(path, 0, "is a directory, not an OBJ file");
  // A file of known size in one read into memory not written first (docs/obj.md); a pipe, which has
  // no size, as a stream into a growing string.
  std::unique_ptr<char[]> block;
  std::string streamed;
  std::string_view bytes;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size > 0 && in.seekg(0, std::ios::beg)) {
    block.reset(new char[std::size_t(size)]);
    in.read(block.get(), size);
    bytes = std::string_view(block.get(), std::size_t(in.gcount()));  // shorter if the file shrank meanwhile
  } else {
    in.clear();
    streamed.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    bytes = streamed;
  }
  if (in.bad()) throw InputError(path, 0, "cannot read the file");
  const std::string directory = directoryOf(path);
  return parse(bytes, path, &directory, report);
}

SurfaceMesh readObjFromBuffer(std::string_view bytes, const std::string& name, ObjReadReport* report) {
  return parse(bytes, name, nullptr, report);
}

void writeObj(std::ostream& out, const SurfaceMesh& mesh, const VertexNormals* normals, std::string_view comment) {
  char buf[128];
  out << "# written by normals-lab\n";
  if (!comment.empty()) out << "# " << comment << "\n";
  for (const Vec3& p : mesh.positions()) {
    std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
    out << buf;
  }
  if (normals) {
    for (Index v = 0; v < mesh.nVertices(); ++v) {
      const Vec3& n = normals->normal[v];
      std::snprintf(buf, sizeof buf, "vn %.17g %.17g %.17g\n", n.x, n.y, n.z);
      out << buf;
    }
  }
  for (Index f = 0; f < mesh.nFaces(); ++f) {
    out << 'f';
    for (Index h = mesh.faceStart()[f]; h < mesh.faceStart()[f + 1]; ++h) {
      const Index i = mesh.tailVertex(h) + 1;
      out << ' ' << i;
      if (normals) out << "//" << i;
    }
    out << '\n';
  }
}

std::string exportComment(Scheme scheme, const VertexNormals& normals) {
  return "vertex normals: " + std::string(schemeId(scheme)) + "; " + std::to_string(normals.countUndefined()) +
         " undefined, written as 0 0 0";
}

std::string objWithNormals(const SurfaceMesh& mesh, const VertexNormals& normals, Scheme scheme) {
  std::ostringstream out;
  writeObj(out, mesh, &normals, exportComment(scheme, normals));
  return std::move(out).str();
}

std::string normalsCsv(const VertexNormals& normals) {
  std::string out = "vertex,nx,ny,nz,defined\n";
  char row[128];
  for (std::size_t v = 0; v < normals.normal.size(); ++v) {
    const Vec3& n = normals.normal[v];
    if (normals.defined[v]) std::snprintf(row, sizeof row, "%zu,%.17g,%.17g,%.17g,1\n", v, n.x, n.y, n.z);
    else
      std::snprintf(row, sizeof row, "%zu,0,0,0,0\n", v);
    out += row;
  }
  return out;
}

void writeObjFile(const std::string& path, const SurfaceMesh& mesh, const VertexNormals* normals,
                  std::string_view comment) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError(path, 0, std::string("cannot write: ") + std::strerror(errno));
    writeObj(out, mesh, normals, comment);
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError(path, 0, "cannot write the file");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(path, 0, "cannot write: " + why);
  }
}

}  // namespace ddg
