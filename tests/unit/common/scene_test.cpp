#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "cosim/common/scene.hpp"
#include "cosim/orchestrator/run.hpp"

using namespace cosim::scene;

namespace {

const char* kValid = R"(dimension: 2
gravity: [0, -9.81]
time:
  end: 0.1
  dt: 0.001
fluid:
  executable: mock_fluid
  density: 1000
solid:
  executable: mock_solid
  particles:
    - {id: 1, position: [0.0, 0.5], diameter: 0.01, density: 2500}
)";

Scene parse(const std::string& text) {
  return Scene::parse(text, "test.yaml", cosim::orchestrator::full_scene_schema());
}

// Parses a scene expected to fail and returns its single issue.
SceneIssue single_issue(const std::string& text) {
  try {
    parse(text);
  } catch (const SceneError& e) {
    EXPECT_EQ(e.issues().size(), 1u) << e.what();
    return e.issues().front();
  }
  ADD_FAILURE() << "scene was accepted";
  return {};
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

}  // namespace

TEST(Scene, ValidSceneGetsDefaults) {
  const Scene s = parse(kValid);
  EXPECT_EQ(s.dimension(), 2);
  EXPECT_EQ(s.root()["coupling"]["scheme"].as<std::string>(), "serial");
  EXPECT_DOUBLE_EQ(s.root()["fluid"]["kinematic_viscosity"].as<double>(), 1e-6);
  EXPECT_DOUBLE_EQ(s.root()["time"]["dt_min"].as<double>(), 1e-9);
  const auto v = as_vector(s.root()["solid"]["particles"][0]["velocity"]);
  EXPECT_EQ(v, (std::vector<double>{0.0, 0.0}));
}

TEST(Scene, UnknownKeySuggestsNearest) {
  const auto issue = single_issue(replace(kValid, "  density: 1000", "  densty: 1000"));
  EXPECT_EQ(issue.file, "test.yaml");
  EXPECT_EQ(issue.line, 8);
  EXPECT_EQ(issue.key, "fluid.densty");
  EXPECT_NE(issue.message.find("did you mean 'density'?"), std::string::npos) << issue.message;
}

// yaml-cpp reads the first of two equal keys: the second must not be ignored without a word.
TEST(Scene, KeyGivenTwiceIsRefused) {
  const auto issue =
      single_issue(replace(kValid, "  density: 1000", "  density: 1000\n  density: 998"));
  EXPECT_EQ(issue.line, 9);
  EXPECT_EQ(issue.key, "fluid.density");
  EXPECT_NE(issue.message.find("is given twice (first at line 8)"), std::string::npos)
      << issue.message;
  const auto in_list =
      single_issue(replace(kValid, "diameter: 0.01,", "diameter: 0.01, diameter: 0.02,"));
  EXPECT_EQ(in_list.key, "solid.particles[0].diameter");
}

// A byte that is not UTF-8, even in a comment, would break InitRequest (a protobuf string).
TEST(Scene, ByteThatIsNotUtf8IsRefusedWithItsLine) {
  const auto issue = single_issue(replace(kValid, "  dt: 0.001", "  dt: 0.001  # caf\xe9 au lait"));
  EXPECT_EQ(issue.line, 5);
  EXPECT_EQ(issue.column, 19);
  EXPECT_NE(issue.message.find("byte 0xE9 is not UTF-8"), std::string::npos) << issue.message;
  // Well-formed UTF-8 in a comment is fine.
  EXPECT_NO_THROW(
      parse(replace(kValid, "  dt: 0.001", "  dt: 0.001  # caf\xc3\xa9, \xe2\x88\x86t")));
  for (const char* bad : {"\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x88"}) {
    EXPECT_THROW(parse(replace(kValid, "  dt: 0.001", std::string("  dt: 0.001  # ") + bad)),
                 SceneError)
        << "accepted " << bad;
  }
}

TEST(Scene, UnknownTopLevelKey) {
  const auto issue = single_issue(std::string(kValid) + "coupling_scheme: serial\n");
  EXPECT_EQ(issue.line, 13);
  EXPECT_NE(issue.message.find("at the top level"), std::string::npos);
}

TEST(Scene, WrongType) {
  const auto issue = single_issue(replace(kValid, "density: 1000", "density: heavy"));
  EXPECT_EQ(issue.line, 8);
  EXPECT_EQ(issue.column, 12);
  EXPECT_EQ(issue.key, "fluid.density");
  EXPECT_NE(issue.message.find("expected a number, found 'heavy'"), std::string::npos);
}

TEST(Scene, MissingRequiredValue) {
  const auto issue = single_issue(replace(kValid, "  dt: 0.001\n", ""));
  EXPECT_EQ(issue.key, "time.dt");
  EXPECT_EQ(issue.line, 4);
  EXPECT_NE(issue.message.find("required key 'dt' is missing"), std::string::npos);
}

TEST(Scene, NegativeDensity) {
  const auto issue = single_issue(replace(kValid, "density: 1000", "density: -1000"));
  EXPECT_EQ(issue.key, "fluid.density");
  EXPECT_EQ(issue.line, 8);
  EXPECT_NE(issue.message.find("must be greater than 0 kg/m^3"), std::string::npos)
      << issue.message;
}

TEST(Scene, NonPositiveTimeStep) {
  const auto issue = single_issue(replace(kValid, "dt: 0.001", "dt: 0"));
  EXPECT_EQ(issue.key, "time.dt");
  EXPECT_EQ(issue.line, 5);
}

TEST(Scene, DimensionMustBeTwoOrThree) {
  const auto issue = single_issue(replace(kValid, "dimension: 2", "dimension: 4"));
  EXPECT_EQ(issue.key, "dimension");
  EXPECT_EQ(issue.line, 1);
  EXPECT_NE(issue.message.find("at most 3"), std::string::npos) << issue.message;
}

TEST(Scene, VectorLengthFollowsDimension) {
  const auto issue = single_issue(replace(kValid, "gravity: [0, -9.81]", "gravity: [0, 0, -9.81]"));
  EXPECT_EQ(issue.key, "gravity");
  EXPECT_NE(issue.message.find("the scene is 2D"), std::string::npos);
}

TEST(Scene, BadChoiceSuggests) {
  const auto issue = single_issue(std::string(kValid) + "coupling:\n  scheme: paralel\n");
  EXPECT_EQ(issue.key, "coupling.scheme");
  EXPECT_NE(issue.message.find("did you mean 'parallel'?"), std::string::npos);
}

TEST(Scene, ListItemsNameTheirIndex) {
  const auto issue = single_issue(replace(kValid, "diameter: 0.01", "diameter: -0.01"));
  EXPECT_EQ(issue.key, "solid.particles[0].diameter");
  EXPECT_EQ(issue.line, 12);
}

TEST(Scene, DuplicateParticleIds) {
  const auto issue = single_issue(
      std::string(kValid) + "    - {id: 1, position: [0.1, 0.5], diameter: 0.01, density: 2500}\n");
  EXPECT_EQ(issue.key, "solid.particles[1].id");
  EXPECT_EQ(issue.line, 13);
}

TEST(Scene, PlainTcpOnlyOnLoopback) {
  const auto issue =
      single_issue(std::string(kValid) + "coupling:\n  transport: tcp\n  address: 0.0.0.0\n");
  EXPECT_EQ(issue.key, "coupling.address");
  EXPECT_NE(issue.message.find("curve"), std::string::npos);
}

// "::1" and host names would fail only when the socket is bound.
TEST(Scene, CouplingAddressIsAnIpv4AddressOrLocalhost) {
  for (const char* bad : {"::1", "my-host", "127.0.0", "256.0.0.1"}) {
    const auto issue = single_issue(std::string(kValid) +
                                    "coupling:\n  transport: tcp\n  address: '" + bad + "'\n");
    EXPECT_EQ(issue.key, "coupling.address") << bad;
    EXPECT_NE(issue.message.find("is not an IPv4 address"), std::string::npos) << issue.message;
  }
  for (const char* good : {"localhost", "127.0.0.1", "127.0.0.2"}) {
    EXPECT_NO_THROW(
        parse(std::string(kValid) + "coupling:\n  transport: tcp\n  address: " + good + "\n"))
        << good;
  }
}

// An integer too large for the key's type would end in a yaml-cpp message naming no key.
TEST(Scene, HugeIntegerIsRefusedWithItsKey) {
  const auto issue =
      single_issue(std::string(kValid) + "checkpoint:\n  keep: 99999999999999999999\n");
  EXPECT_EQ(issue.key, "checkpoint.keep");
  EXPECT_EQ(issue.line, 14);
  EXPECT_NE(issue.message.find("expected an integer of at most 2147483647"), std::string::npos)
      << issue.message;
  const auto id = single_issue(replace(kValid, "id: 1,", "id: 99999999999999999999,"));
  EXPECT_EQ(id.key, "solid.particles[0].id");
}

TEST(Scene, InvalidYamlNamesLine) {
  const auto issue = single_issue("dimension: 2\ntime: [1, 2\n");
  EXPECT_GE(issue.line, 2);
  EXPECT_NE(issue.message.find("not valid YAML"), std::string::npos);
}

TEST(Scene, ReportsAllProblemsAtOnce) {
  std::string text = replace(kValid, "density: 1000", "density: -1");
  text = replace(text, "end: 0.1", "ends: 0.1");
  try {
    parse(text);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.issues().size(), 3u) << e.what();  // unknown 'ends', missing 'end', density
  }
}

TEST(Scene, ReferenceDocumentIsUpToDate) {
  std::ifstream in(std::string(COSIM_SOURCE_DIR) + "/docs/scenes.md");
  ASSERT_TRUE(in) << "docs/scenes.md is missing";
  std::stringstream text;
  text << in.rdbuf();
  const std::string generated = reference_markdown(cosim::orchestrator::full_scene_schema());
  EXPECT_NE(text.str().find(generated), std::string::npos)
      << "docs/scenes.md is out of date: regenerate it with `build/bin/cosim --scene-reference "
         "> docs/scenes.md`";
}

// Equal trees of values, whatever their YAML style (flow or block).
bool same_values(const YAML::Node& a, const YAML::Node& b) {
  if (a.Type() != b.Type() || a.size() != b.size()) return false;
  if (a.IsScalar()) return a.Scalar() == b.Scalar();
  if (a.IsSequence()) {
    for (std::size_t k = 0; k < a.size(); ++k)
      if (!same_values(a[k], b[k])) return false;
    return true;
  }
  for (const auto& entry : a) {
    const std::string key = entry.first.as<std::string>();
    if (!b[key] || !same_values(entry.second, b[key])) return false;
  }
  return true;
}

// The settings the run prints: the file's values as written, every default filled in and
// marked, and parsing them again gives the same scene.
TEST(Scene, SettingsListEveryDefaultMarked) {
  const Scene scene = parse(kValid);
  const std::string settings = scene.settings_yaml();
  EXPECT_NE(settings.find("  density: 1000\n"), std::string::npos) << settings;
  EXPECT_NE(settings.find("  kinematic_viscosity: 1e-6  # default\n"), std::string::npos)
      << settings;
  EXPECT_NE(settings.find("\ncoupling: {scheme: serial, "), std::string::npos) << settings;
  EXPECT_NE(settings.find("max_message_bytes: 2147483648}  # default\n"), std::string::npos)
      << settings;
  EXPECT_EQ(settings.find("end: 0.1  # default"), std::string::npos) << settings;
  EXPECT_TRUE(same_values(parse(settings).root(), scene.root())) << settings;
}

// A partner that is not a built-in one owns its section: cosim checks the partner keys and
// passes every other key on; a built-in partner's section is checked key by key.
TEST(Scene, AForeignPartnersSectionIsCheckedOnlyForThePartnerKeys) {
  const std::string foreign = R"(dimension: 2
gravity: [0, -9.81]
time: {end: 0.1, dt: 0.001}
fluid:
  executable: ./my_lbm_fluid
  lattice: d2q9
  threads: 2
)";
  const auto parse_own = [](const std::string& text) {
    return Scene::parse(text, "test.yaml", cosim::orchestrator::scene_schema_for(text));
  };
  const auto scene = parse_own(foreign);
  EXPECT_EQ(scene.root()["fluid"]["lattice"].as<std::string>(), "d2q9");
  EXPECT_EQ(scene.root()["fluid"]["arguments"].size(), 0u);  // the partner keys' defaults
  try {
    parse_own(replace(foreign, "threads: 2", "threads: -2"));
    ADD_FAILURE() << "a negative thread count was accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.issues().front().key, "fluid.threads");
  }
  try {
    parse_own(replace(foreign, "./my_lbm_fluid", "isph"));
    ADD_FAILURE() << "isph's section with an unknown key was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'lattice'"), std::string::npos);
  }
}
