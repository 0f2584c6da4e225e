// Every reader through the tool that uses it, on the bad-input corpus in
// tests/bad_input/READER/ and on cases made here (binary, enormous, deeply
// nested, a folder where a file belongs, an output folder that takes no
// files). Each must end in exit 2 and one line "tool: FILE: what (where)"
// naming the bad file, and leave the folder it ran in exactly as it was.

#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "pipeline.h"

namespace cf::test {
namespace {

const fs::path kCorpus = fs::path(CF_SOURCE_DIR) / "tests/bad_input";

const char* const kQuadObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\nf 1/1 3/3 "
    "4/4\n";
const char* const kGoodScene =
    R"({"camera": {"eye": [0, -4, 2], "target": [0, 0, 0], "up": [0, 0, 1]},
  "film": {"width": 16, "height": 12, "spp": 1}, "environment": {"constant": [1, 1, 1]},
  "materials": {"grey": {"type": "diffuse"}}, "objects": [{"mesh": "sheet.obj", "material": "grey"}]})";

// How a reader is reached: the tool's command line with {in} (the bad file)
// and {dir} (the case's folder), and the good files the command also needs.
struct Reader {
  std::string tool, args;
  std::map<std::string, std::string> support;
};

const std::map<std::string, Reader>& readers() {
  static const std::map<std::string, Reader> r = {
      {"svg", {"curvefold-mesh", "{in} -o {dir}/mesh.fold --obj {dir}/mesh.obj", {}}},
      {"pattern_fold", {"curvefold-mesh", "{in} -o {dir}/mesh.fold", {}}},
      {"mesh_fold", {"curvefold-fold", "{in} -o {dir}/out --max-angle 4", {}}},
      {"obj_render",
       {"curvefold-render",
        "{dir}/scene.json --mesh {in} -o {dir}/frame.exr",
        {{"scene.json", kGoodScene}, {"sheet.obj", kQuadObj}}}},
      {"obj_deform", {"curvefold-deform", "{in} -o {dir}/out.obj --report {dir}/report.json", {}}},
      {"obj_diff", {"curvefold-diff", "{in} {dir}/good.obj", {{"good.obj", kQuadObj}}}},
      {"scene", {"curvefold-render", "{in} -o {dir}/frame.exr --png {dir}/frame.png", {{"sheet.obj", kQuadObj}}}},
      {"constraints",
       {"curvefold-deform", "{dir}/quad.obj --constraints {in} -o {dir}/out.obj", {{"quad.obj", kQuadObj}}}},
  };
  return r;
}

std::string expand(std::string s, const fs::path& in, const fs::path& dir) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{in}", q(in)}, {"{dir}", dir.string()}})
    for (size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), value);
  return s;
}

struct Outcome {
  ToolRun run;
  std::string line;  // stderr without the "tool: " prefix and the newline
};

// Runs `reader` on `in` (already in `dir`) and checks what every case must:
// exit 2, one line, starting with the bad file's path, and `dir` unchanged.
Outcome expect_refused(const std::string& reader, const fs::path& dir, const fs::path& in,
                       const fs::path& named = {}) {
  const Reader& r = readers().at(reader);
  for (const auto& [name, text] : r.support)
    if (!fs::exists(dir / name)) write_file_atomic(dir / name, text);
  const auto before = files_in(dir);
  Outcome o;
  o.run = run_tool(tool(r.tool) + " " + expand(r.args, in, dir),
                   dir.parent_path() / (dir.filename().string() + ".err"));
  const std::string& err = o.run.err;
  EXPECT_EQ(o.run.status, 2) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(err.rfind(r.tool + ": ", 0), 0u) << err;
  o.line = err.substr(std::min(err.size(), r.tool.size() + 2));
  if (!o.line.empty() && o.line.back() == '\n') o.line.pop_back();
  const fs::path file = named.empty() ? in : named;
  EXPECT_EQ(o.line.rfind(file.string() + ": ", 0), 0u) << "names " << file << ": " << err;
  EXPECT_TRUE(files_in(dir) == before) << "wrote into " << dir << " (" << err << ")";
  EXPECT_FALSE(fs::exists(dir / "out")) << err;
  return o;
}

// One committed corpus file through one reader; `what` is the rest of the
// line after "FILE: ".
void corpus_case(const std::string& reader, const std::string& file, const std::string& what) {
  SCOPED_TRACE(reader + " " + file);
  const fs::path dir = test_subdir(reader + "-" + fs::path(file).stem().string());
  const fs::path in = dir / fs::path(file).filename();
  fs::copy_file(kCorpus / file, in);
  const Outcome o = expect_refused(reader, dir, in);
  if (!what.empty()) EXPECT_EQ(o.line.substr(std::min(o.line.size(), in.string().size() + 2)), what) << o.run.err;
}

TEST(BadInput, Svg) {
  const std::pair<const char*, const char*> cases[] = {
      {"empty", "empty file"},
      {"truncated", "malformed XML: Error parsing element attribute (line 1)"},
      {"wrong-type", "bad x1=\"fifty\" (v)"},
      {"out-of-range", "width=\"-100mm\" is not positive (<svg> #1)"},
      {"nan", "bad y1=\"NaN\" (v)"},
      {"inf", "bad x2=\"1e999\" (v)"},
      {"huge-coordinates", "coordinate 1e+308 mm is out of range (|x| > 1e7 mm) (v)"},
      {"absurd-precision",
       "flattening the curves needs about 5.24e+07 points, more than the limit of 1e+06 (raise it with "
       "CF_MAX_CURVE_POINTS=N)"},
      {"wrong-encoding", "not valid UTF-8 (line 2)"},
      {"not-svg", "root element is <html>, not <svg>"},
      {"bad-path", "bad path data: expected a number at end of data (offset 8) (v)"}};
  for (const auto& [f, what] : cases) corpus_case("svg", std::string("svg/") + f + ".svg", what);
}

TEST(BadInput, FoldPattern) {
  const std::pair<const char*, const char*> cases[] = {
      {"empty", "empty file"},
      {"truncated",
       "malformed JSON: syntax error while parsing array - unexpected end of input; expected ']' "
       "(line 1)"},
      {"wrong-type", "expected an array, found string (edges_assignment)"},
      {"out-of-range", "fold angle beyond \u00b1180 degrees (edges_foldAngle[4])"},
      {"inf", "malformed JSON: number overflow parsing '1e999' (line 1)"},
      {"nan",
       "malformed JSON: syntax error while parsing value - invalid literal; last read: '1,N' (line "
       "1)"},
      {"negative-index", "index -2 out of range (4 vertices) (edges_vertices[4][1])"},
      {"not-an-object", "expected an object, found array (top level)"},
      {"wrong-encoding", ""}};  // the message quotes the undecodable byte
  for (const auto& [f, what] : cases)
    corpus_case("pattern_fold", std::string("pattern_fold/") + f + ".fold", what);
}

TEST(BadInput, MeshFold) {
  const std::pair<const char*, const char*> cases[] = {
      {"empty", "empty file"},
      {"truncated",
       "malformed JSON: syntax error while parsing array - unexpected end of input; expected ']' "
       "(line 1)"},
      {"wrong-type", "expected an array, found string (faces_vertices)"},
      {"out-of-range", "index 9 out of range (4 vertices) (faces_vertices[1][2])"},
      {"inf", "malformed JSON: number overflow parsing '1e999' (line 1)"},
      {"quads", "face has 4 vertices; mesh.fold must be triangles (faces_vertices[0])"},
      {"no-creases", "no mountain or valley crease between two faces: nothing to fold (edges_assignment)"},
      {"zero-targets", "every mountain and valley crease has a 0° target: nothing to fold (edges_foldAngle)"}};
  for (const auto& [f, what] : cases) corpus_case("mesh_fold", std::string("mesh_fold/") + f + ".fold", what);
}

TEST(BadInput, Obj) {
  const std::pair<const char*, const char*> cases[] = {
      {"empty", "no faces in OBJ file"},
      {"truncated", "face needs at least 3 vertices (line 4)"},
      {"wrong-type", "malformed number \"zero\" (line 2)"},
      {"out-of-range", "vertex index 9 out of range (3) (line 4)"},
      {"nan", "number is not finite (line 3)"},
      {"inf", "number is not finite (line 3)"},
      {"overflow-index", "malformed vertex index \"99999999999999999999\" (line 4)"},
      {"no-faces", "no faces in OBJ file"},
      {"wrong-encoding", "no faces in OBJ file"}};
  for (const char* reader : {"obj_render", "obj_deform", "obj_diff"})
    for (const auto& [f, what] : cases)
      corpus_case(reader, std::string("obj/") + f + ".obj", std::string(reader) == "obj_diff" ? "" : what);
}

TEST(BadInput, Scene) {
  const std::pair<const char*, const char*> cases[] = {
      {"empty", ""},
      {"truncated", ""},
      {"wrong-type", "expected an integer, found string (film.width)"},
      {"out-of-range", "must be in (0, 180) (camera.fov_deg)"},
      {"inf", "malformed JSON: number overflow parsing '1e999' (line 1)"},
      {"huge-image",
       "a 1000000x1000000 image needs about 1e+12 pixels, more than the limit of 6.71e+07 (raise "
       "it with "
       "CF_MAX_PIXELS=N)"},
      {"huge-spp",
       "a 640x480 image at 1000000000 spp needs about 3.07e+14 samples, more than the limit of "
       "1e+11 (raise it "
       "with CF_MAX_SAMPLES=N)"},
      {"missing-mesh", ""},
      {"mesh-is-folder", ""},
      {"unknown-key", "unknown key 'lens' (lens)"},
      {"wrong-encoding", ""}};
  for (const auto& [f, what] : cases) corpus_case("scene", std::string("scene/") + f + ".json", what);
  // The texture, not the scene, is the bad file.
  const fs::path dir = test_subdir("scene-bad-texture");
  fs::copy_file(kCorpus / "scene/bad-texture.json", dir / "scene.json");
  fs::copy_file(kCorpus / "scene/bad.png", dir / "bad.png");
  (void)expect_refused("scene", dir, dir / "scene.json", dir / "bad.png");
  const fs::path missing = test_subdir("scene-missing-texture");
  fs::copy_file(kCorpus / "scene/missing-texture.json", missing / "scene.json");
  (void)expect_refused("scene", missing, missing / "scene.json", missing / "missing.exr");
}

TEST(BadInput, Constraints) {
  const std::pair<const char*, const char*> cases[] = {
      {"empty", "empty file"},
      {"truncated",
       "malformed JSON: syntax error while parsing array - unexpected end of input; expected ']' "
       "(line 1)"},
      {"wrong-type", "expected an array, found string (fixed[0].vertices)"},
      {"out-of-range", "vertex index 70 out of range (4 vertices) (fixed[0].vertices[2])"},
      {"inf", "malformed JSON: number overflow parsing '1e999' (line 1)"},
      {"huge-substeps", "expected an integer from 1 to 10000, found 1e+09 (substeps)"},
      {"not-an-object", "expected an object, found array (top level)"},
      {"wrong-encoding", ""}};
  for (const auto& [f, what] : cases) corpus_case("constraints", std::string("constraints/") + f + ".json", what);
}

// The kinds no committed file should carry, made for every reader here.
struct Made {
  std::string reader, ext;
  bool json;  // nested as JSON arrays, else as SVG groups (OBJ has no nesting)
};
const std::vector<Made> kMade = {{"svg", ".svg", false},        {"pattern_fold", ".fold", true},
                                 {"mesh_fold", ".fold", true},  {"obj_render", ".obj", false},
                                 {"obj_deform", ".obj", false}, {"scene", ".json", true},
                                 {"constraints", ".json", true}};

std::string what_of(const Outcome& o, const fs::path& in) {
  return o.line.substr(std::min(o.line.size(), in.string().size() + 2));
}

TEST(BadInput, Binary) {
  std::mt19937 rng(12345);
  std::string bytes(4096, '\0');
  for (char& c : bytes) c = static_cast<char>(rng());
  for (const Made& m : kMade) {
    SCOPED_TRACE(m.reader);
    const fs::path dir = test_subdir(m.reader + "-binary");
    write_file_atomic(dir / ("binary" + m.ext), bytes);
    (void)expect_refused(m.reader, dir, dir / ("binary" + m.ext));
  }
}

TEST(BadInput, EnormousIsRefusedBeforeItIsRead) {
  for (const Made& m : kMade) {
    SCOPED_TRACE(m.reader);
    const fs::path dir = test_subdir(m.reader + "-enormous");
    const fs::path in = dir / ("enormous" + m.ext);
    write_file_atomic(in, "");
    fs::resize_file(in, 3ull << 30);  // sparse: 3 GB that take no disk
    const auto t0 = std::chrono::steady_clock::now();
    const Outcome o = expect_refused(m.reader, dir, in);
    EXPECT_EQ(what_of(o, in),
              "is 3072 MB, more than the 1024 MB an input may have (raise it with CF_MAX_INPUT_MB=N)");
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(20)) << "read it all first";
  }
}

TEST(BadInput, DeeplyNested) {
  const int depth = 100000;
  for (const Made& m : kMade) {
    if (m.ext == ".obj") continue;
    SCOPED_TRACE(m.reader);
    const fs::path dir = test_subdir(m.reader + "-nested");
    const fs::path in = dir / ("nested" + m.ext);
    std::string text;
    if (m.json) {
      text = "{\"a\": " + std::string(depth, '[') + std::string(depth, ']') + "}";
    } else {
      text = R"(<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="100mm" viewBox="0 0 100 100">)";
      for (int k = 0; k < depth; ++k) text += "<g>";
      text += R"(<line x1="0" y1="0" x2="100" y2="100" stroke="#0000ff"/>)";
      for (int k = 0; k < depth; ++k) text += "</g>";
      text += "</svg>";
    }
    write_file_atomic(in, text);
    (void)expect_refused(m.reader, dir, in);
  }
}

TEST(BadInput, AFolderWhereAFileBelongs) {
  for (const Made& m : kMade) {
    SCOPED_TRACE(m.reader);
    const fs::path dir = test_subdir(m.reader + "-folder");
    const fs::path in = dir / ("folder" + m.ext);
    fs::create_directory(in);
    const Outcome o = expect_refused(m.reader, dir, in);
    EXPECT_EQ(what_of(o, in), "cannot read: is a directory");
  }
}

TEST(BadInput, OutputsThatCannotBeWritten) {
  // An output under a regular file (no folder there) and an output that is a
  // folder: refused before any work, for every tool that writes.
  const fs::path dir = test_subdir("outputs");
  write_file_atomic(dir / "quad.obj", kQuadObj);
  write_file_atomic(dir / "sheet.obj", kQuadObj);
  write_file_atomic(dir / "scene.json", kGoodScene);
  write_file_atomic(dir / "file", "x");
  fs::create_directory(dir / "folder.exr");
  const fs::path pattern = fs::path(CF_SOURCE_DIR) / "patterns/single-crease.svg";
  struct Case {
    std::string tool, args;
    fs::path named;
  };
  const std::vector<Case> cases = {
      {"curvefold-mesh", q(pattern) + " -o {dir}/file/mesh.fold", dir / "file/mesh.fold"},
      {"curvefold-mesh", q(pattern) + " -o {dir}/mesh.fold --obj {dir}/folder.exr", dir / "folder.exr"},
      {"curvefold-fold", "{dir}/quad.obj -o {dir}/file/out", dir / "file/out"},
      {"curvefold-fold", "{dir}/quad.obj -o {dir}/file", dir / "file"},
      {"curvefold-render", "{dir}/scene.json -o {dir}/file/frame.exr", dir / "file/frame.exr"},
      {"curvefold-render", "{dir}/scene.json -o {dir}/frame.exr --png {dir}/nofolder/frame.png",
       dir / "nofolder/frame.png"},
      {"curvefold-render", "{dir}/scene.json -o {dir}/folder.exr", dir / "folder.exr"},
      {"curvefold-deform", "{dir}/quad.obj -o {dir}/file/out.obj", dir / "file/out.obj"},
      {"curvefold-deform", "{dir}/quad.obj -o {dir}/out.obj --report {dir}/file/r.json", dir / "file/r.json"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const auto before = files_in(dir);
    const ToolRun r = run_tool(tool(c.tool) + " " + expand(c.args, "", dir), test_path("outputs.err"));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind(c.tool + ": " + c.named.string() + ": cannot write", 0), 0u) << r.err;
    EXPECT_TRUE(files_in(dir) == before) << r.err;
  }
  if (::geteuid() == 0) {
    std::printf("running as root: a read-only folder would still take files, its case is skipped\n");
    return;
  }
  const fs::path locked = test_subdir("locked");
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  const ToolRun r = run_tool(tool("curvefold-render") + " " + q(dir / "scene.json") + " -o " + q(locked / "f.exr"),
                             test_path("locked.err"));
  fs::permissions(locked, fs::perms::owner_all);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("curvefold-render: " + (locked / "f.exr").string() + ": cannot write", 0), 0u) << r.err;
}

TEST(BadInput, StateJsonOfAResumedFold) {
  // A real fold stopped after step 1, then its state.json damaged.
  const fs::path mesh = curved_mesh();
  const std::string fold = tool("curvefold-fold") + " " + q(mesh) + " --max-angle 4";
  const struct {
    std::string name, text, what;
  } cases[] = {{"empty", "", ""},
               {"truncated", "{\"step\": 1, \"input", ""},
               {"wrong-type", "{\"step\": \"one\"}", ""},
               {"binary", std::string("\x89\0\xff{", 4), ""},
               {"nested", std::string(100000, '[') + std::string(100000, ']'), ""}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path out = test_subdir("state-" + c.name);
    ASSERT_EQ(run_tool(fold + " -o " + q(out) + " --stop-after 1", test_path("state.err")).status, 0);
    write_file_atomic(out / "state.json", c.text);
    const auto before = files_in(out);
    const ToolRun r = run_tool(fold + " -o " + q(out) + " --resume", test_path("state.err"));
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("curvefold-fold: " + (out / "state.json").string() + ": ", 0), 0u) << r.err;
    EXPECT_TRUE(files_in(out) == before) << r.err;
  }
}

TEST(BadInput, Images) {
  // Textures the scene names: empty, truncated, not an image, a folder.
  const struct {
    std::string name, bytes;
  } cases[] = {{"empty.png", ""},
               {"truncated.png", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0", 18)},
               {"text.png", "not a png"},
               {"empty.exr", ""},
               {"truncated.exr", std::string("\x76\x2f\x31\x01\x02\0\0\0channels", 16)}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path dir =
        test_subdir("image-" + fs::path(c.name).stem().string() + fs::path(c.name).extension().string().substr(1));
    write_file_atomic(dir / c.name, c.bytes);
    write_file_atomic(dir / "scene.json",
                      R"({"camera": {"eye": [0, -4, 2], "target": [0, 0, 0], "up": [0, 0, 1]},
      "film": {"width": 16, "height": 12, "spp": 1}, "environment": {"map": ")" +
                          c.name + R"("},
      "materials": {"grey": {"type": "diffuse"}}, "objects": [{"mesh": "sheet.obj", "material": "grey"}]})");
    (void)expect_refused("scene", dir, dir / "scene.json", dir / c.name);
  }
}

}  // namespace
}  // namespace cf::test
