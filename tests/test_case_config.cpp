// The case YAML every case shares: points from a list or from a sweep (the cartesian product,
// labelled by a format), variants overriding shared settings and tolerances, and the key log:
// a key nothing reads is an InputError naming the file and the key. Every case of the project is
// audited (each point prepared without running) so that none leaves a key unread.
#include "cases/impact/impact_case.hpp"
#include "harness/case_config.hpp"
#include "harness/registry.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace vdem;
using namespace vdem::verification;

namespace {

std::string write_case(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "vdem_test_case_config";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / (name + ".yaml")).string();
  std::ofstream(path) << text;
  return path;
}

CaseConfig load(const std::string& name, const std::string& text) {
  return CaseConfig::load_file("/data", write_case(name, text));
}

const char* kSweep = R"(name: T
requirement: r
source: s
settings:
  k_n: 1.0e5
  sphere: {radius: 0.1, speed: 2.0}
tolerances: {error: 1.0e-3}
variants:
  default: {integrator: velocity_verlet}
  fine:
    integrator: symplectic_euler
    k_n: 2.0e5
    tolerances: {error: 1.0e-4}
sweep:
  label: kn{k}.en{e:.1f}.{law}
  k: [5e4, 5.0e5]
  e: [0.5, 1]
  law: [lsd]
)";

// A reader that reads what a case of kSweep would.
void read_all(const CaseConfig& c) {
  for (const std::string& v : c.variants()) {
    (void)c.number(v, "k_n");
    (void)c.positive(v, "sphere.radius");
    (void)c.positive(v, "sphere.speed");
    (void)c.integrator(v, "integrator");
    (void)c.tolerance(v, "error");
  }
  for (const Point& p : c.points()) {
    (void)p.value("k");
    (void)p.value("e");
    (void)p.option("law");
  }
}

// The message of the InputError that f throws, or "" if it throws none.
template <class F> std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST(CaseConfig, SweepIsTheCartesianProductFirstListOutermost) {
  const CaseConfig c = load("sweep", kSweep);
  const auto& pts = c.points();
  ASSERT_EQ(pts.size(), 4u);
  // {k} as written in the file, {e:.1f} formatted.
  EXPECT_EQ(pts[0].label, "kn5e4.en0.5.lsd");
  EXPECT_EQ(pts[1].label, "kn5e4.en1.0.lsd");
  EXPECT_EQ(pts[2].label, "kn5.0e5.en0.5.lsd");
  EXPECT_EQ(pts[3].label, "kn5.0e5.en1.0.lsd");
  EXPECT_EQ(pts[2].value("k"), 5e5);
  EXPECT_EQ(pts[3].value("e"), 1.0);
  EXPECT_EQ(pts[0].option("law"), "lsd");
}

TEST(CaseConfig, VariantsOverrideSharedSettingsAndTolerances) {
  const CaseConfig c = load("variants", kSweep);
  EXPECT_EQ(c.variants(), (std::vector<std::string>{"default", "fine"}));
  EXPECT_EQ(c.number("default", "k_n"), 1e5);
  EXPECT_EQ(c.number("fine", "k_n"), 2e5);
  EXPECT_EQ(c.tolerance("default", "error"), 1e-3);
  EXPECT_EQ(c.tolerance("fine", "error"), 1e-4);
  EXPECT_EQ(c.integrator("fine", "integrator"), IntegratorKind::SymplecticEuler);
  EXPECT_TRUE(c.has("default", "sphere"));
  EXPECT_FALSE(c.has("default", "sphere.mass"));
  EXPECT_NE(error_of([&] { (void)c.number("default", "missing"); }).find("settings.missing"),
            std::string::npos);
}

TEST(CaseConfig, AVariantsToleranceListHasItsOwnAndTheSharedOnesItDoesNotOverride) {
  const CaseConfig c = load("variant_tolerances", R"(name: T
requirement: r
source: s
tolerances: {error: 1.0e-3, shared_only: 2.0}
variants:
  default: {}
  fine:
    tolerances: {error: 1.0e-4, own: 5.0}
  other:
    tolerances: {unrelated: 7.0}
points: [{label: a}]
)");
  EXPECT_EQ(c.describe_tolerances("default"), "error = 1.0e-3; shared_only = 2.0");
  EXPECT_EQ(c.describe_tolerances("fine"), "error = 1.0e-4; own = 5.0; shared_only = 2.0");
  // Describing reads nothing.
  EXPECT_NE(error_of([&] { c.require_all_read(); }), "");
}

TEST(CaseConfig, EveryKeyReadPassesTheAudit) {
  const CaseConfig c = load("all_read", kSweep);
  read_all(c);
  EXPECT_NO_THROW(c.require_all_read());
}

TEST(CaseConfig, AKeyNothingReadsIsAnInputErrorNamingFileAndKey) {
  std::string text = kSweep;
  text.replace(text.find("  k_n: 1.0e5\n"), 0, "  unused_limit: 3.0\n");
  const CaseConfig c = load("unread", text);
  read_all(c);
  const std::string e = error_of([&] { c.require_all_read(); });
  EXPECT_NE(e.find("unread.yaml:5: settings.unused_limit: never read by the case"),
            std::string::npos)
      << e;
}

TEST(CaseConfig, AnUnreadToleranceOrSweepListIsReported) {
  std::string text = kSweep;
  text.replace(text.find("tolerances: {error: 1.0e-3}"), 27,
               "tolerances: {error: 1.0e-3, forgotten: 0.5}");
  const CaseConfig c = load("unread_tolerance", text);
  read_all(c);
  EXPECT_NE(error_of([&] { c.require_all_read(); }).find("tolerances.forgotten"),
            std::string::npos);

  const CaseConfig d = load("unread_sweep", kSweep);
  for (const std::string& v : d.variants()) {
    (void)d.number(v, "k_n");
    (void)d.positive(v, "sphere.radius");
    (void)d.positive(v, "sphere.speed");
    (void)d.integrator(v, "integrator");
    (void)d.tolerance(v, "error");
  }
  for (const Point& p : d.points()) { // the law is never asked for
    (void)p.value("k");
    (void)p.value("e");
  }
  EXPECT_NE(error_of([&] { d.require_all_read(); }).find("sweep.law: never read"),
            std::string::npos);
}

TEST(CaseConfig, ExplicitPointsAndTheirKeys) {
  const CaseConfig c = load("points", R"(name: T
requirement: r
source: s
points:
  - {label: a, x: 1.5, law: hertz}
  - {label: b, x: 2.5, law: lsd, extra: 1}
)");
  ASSERT_EQ(c.points().size(), 2u);
  EXPECT_EQ(c.variants(), std::vector<std::string>{"default"});
  for (const Point& p : c.points()) {
    (void)p.value("x");
    (void)p.option("law");
  }
  EXPECT_NE(error_of([&] { c.require_all_read(); }).find("points[1].extra: never read"),
            std::string::npos);
  EXPECT_NE(error_of([&] { (void)c.points()[0].value("y"); }).find("points[0].y: missing"),
            std::string::npos);
}

TEST(CaseConfig, BadFilesAreInputErrors) {
  const std::string head = "name: T\nrequirement: r\nsource: s\n";
  EXPECT_NE(error_of([&] {
              load("unknown_top", head + "points: [{label: a}]\nlimits: 1\n");
            }).find("limits: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load("both", head + "points: [{label: a}]\nsweep: {label: x}\n");
            }).find("either points"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load("dup", head + "sweep: {label: same, k: [1, 2]}\n");
            }).find("duplicate point label 'same'"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load("badlabel", head + "sweep: {label: 'k{q}', k: [1, 2]}\n");
            }).find("'{q}' names no swept key"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load("negtol", head + "points: [{label: a}]\ntolerances: {x: -1}\n");
            }).find("tolerances.x: must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load("firstvariant", head + "points: [{label: a}]\nvariants: {mfix: {}}\n");
            }).find("the first variant must be 'default'"),
            std::string::npos);
}

// A sweep's points are its lists' cartesian product: a few short lists can ask for more points
// than memory holds (20 lists of 10 values: 1e20, more than a 64-bit count). Refused before any
// point is made, with the count, up to kMaxCasePoints.
TEST(CaseConfig, ASweepOfTooManyPointsIsRefusedBeforeItIsMade) {
  const std::string head = "name: T\nrequirement: r\nsource: s\nsweep:\n  label: 'p{a}'\n";
  std::string big = head, huge = head;
  for (char k = 'a'; k < 'a' + 5; ++k) // 10^5 points
    big += std::string("  ") + k + ": [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]\n";
  for (char k = 'a'; k < 'a' + 20; ++k) // 10^20: the product overflows 64 bits
    huge += std::string("  ") + k + ": [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]\n";
  EXPECT_NE(
      error_of([&] { load("big_sweep", big); }).find("sweep: 100000 points, more than the 10000"),
      std::string::npos);
  EXPECT_NE(error_of([&] { load("huge_sweep", huge); }).find("more than the 10000"),
            std::string::npos);
  // At the bound it is read (10^4 points with distinct labels).
  std::string at = "name: T\nrequirement: r\nsource: s\nsweep:\n  label: 'p{a}{b}{c}{d}'\n";
  for (char k = 'a'; k < 'a' + 4; ++k)
    at += std::string("  ") + k + ": [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]\n";
  EXPECT_EQ(load("at_bound", at).points().size(), kMaxCasePoints);
}

TEST(CaseConfig, ADuplicateKeyInAnyMappingIsAnInputError) {
  // yaml-cpp keeps both and a lookup finds the first: the second would be ignored silently.
  const std::string head = "name: T\nrequirement: r\nsource: s\n";
  EXPECT_NE(error_of([&] {
              load("dup_nested", head + "settings:\n  sphere: {radius: 0.1, radius: 0.2}\n"
                                        "points: [{label: a}]\n");
            }).find("dup_nested.yaml:5: settings.sphere.radius: given twice on line 5"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load("dup_top", head + "points: [{label: a}]\nname: U\n");
            }).find("dup_top.yaml:5: name: given twice, on lines 1 and 5"),
            std::string::npos);
}

// Every case of the project, audited as `vdem ctest-script` audits them after each build: each
// point of each variant prepared (without running), and then every key of its case.yaml read.
TEST(CaseConfig, EveryCaseOfTheProjectReadsEveryKeyOfItsYaml) {
  const Registry r = make_registry(VDEM_DATA_ROOT);
  ASSERT_GE(r.cases().size(), 10u);
  for (const auto& c : r.cases())
    EXPECT_EQ(error_of([&] { audit_case(*c); }), "") << c->name();
}

TEST(CaseConfig, AStudyBlockNeedsAStudyRun) {
  // A case with a study: block that implements no study_run says so instead of studying zeros.
  class NoStudy final : public ConfiguredCase {
  public:
    using ConfiguredCase::ConfiguredCase;
    PointRun prepare(const Point& p, const std::string&) const override {
      return [p] { return PointResult{p, {}, {}, {}}; };
    }
  };
  const NoStudy c(load("study", R"(name: T
requirement: r
source: s
points: [{label: a}]
study: {point: a, max_fraction: 0.1, min_fraction: 0.01, count: 3, fit_below: 0.1,
        expected_order: {velocity_verlet: 1.0}, order_tolerance: 0.3, why: w}
)"));
  ASSERT_TRUE(c.supports_study());
  ASSERT_EQ(c.studies().size(), 1u);
  EXPECT_EQ(c.studies()[0].count, 3);
  EXPECT_EQ(c.studies()[0].variant, "default"); // a study without variant: the default's
  EXPECT_THROW((void)c.study_run(c.points("default")[0], "default", "velocity_verlet", 0.1),
               std::logic_error);
  EXPECT_NO_THROW(audit_case(c)); // the study block was read (studies)
}

// study: may list several studies, one per variant, each on that variant's settings; a variant
// named twice or not at all, or an unknown point, is an InputError naming the list entry.
TEST(CaseConfig, StudiesAreOnePerVariant) {
  const std::string head = R"(name: T
requirement: r
source: s
points: [{label: a}, {label: b}]
variants: {default: {}, clamp: {}}
)";
  const std::string rest = R"(max_fraction: 0.1, min_fraction: 0.01, count: 3, fit_below: 0.1,
     expected_order: {event_rk4: 4.0}, order_tolerance: 0.3, why: w}
)";
  const CaseConfig c = load("studies", head + "study:\n  - {point: a, " + rest +
                                           "  - {variant: clamp, point: b, " + rest);
  const std::vector<StudySpec> st = c.studies();
  ASSERT_EQ(st.size(), 2u);
  EXPECT_EQ(st[0].variant, "default");
  EXPECT_EQ(st[0].point, "a");
  EXPECT_EQ(st[1].variant, "clamp");
  EXPECT_EQ(st[1].point, "b");
  EXPECT_EQ(st[1].expected_order.at("event_rk4"), 4.0);
  EXPECT_NE(error_of([&] {
              load("twice", head + "study:\n  - {point: a, " + rest +
                                "  - {variant: default, point: b, " + rest);
            }).find("study[1].variant: a second study of variant 'default'"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load("novariant", head + "study: {variant: coarse, point: a, " + rest);
            }).find("study.variant: no variant 'coarse'"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load("nopoint", head + "study:\n  - {variant: clamp, point: c, " + rest);
            }).find("study[0].point: no point 'c'"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              load("empty", head + "study: []\n");
            }).find("study: must be a study (a map) or a non-empty list of them"),
            std::string::npos);
}

// The impact shape (HEADON, SPHERE_PLANE, CHUNG_OOI_3) names the file, the key and the problem
// for each bad input it reads, before anything runs.
TEST(ImpactShape, BadSettingsAndPointsAreInputErrorsNamingTheKey) {
  const auto error_for = [&](const std::string& name, const std::string& settings,
                             const std::string& point) {
    const std::string text = "name: T\nrequirement: r\nsource: s\nshape: impact\nsettings:\n"
                             "  partner: rigid_plane\n  integrator: velocity_verlet\n"
                             "  steps_per_contact: 2000\n  lsd_stiffness: 1.0e7\n"
                             "  reference_steps_per_contact: 4000\n" +
                             settings +
                             "tolerances: {relative_error: 1.0e-3, restitution_absolute: 1.0e-3,"
                             " reference_convergence: 1.0e-10, restitution_speed_spread: 1.0e-3}\n"
                             "points:\n  - " +
                             point + "\n";
    const auto c = make_case_shape_impact(load(name, text));
    return error_of([&] { (void)c->prepare(c->points("default")[0], "default"); });
  };
  const std::string sphere =
      "  sphere: {radius: 0.01, density: 2800.0, youngs_modulus: 4.8e10, poisson_ratio: 0.2, "
      "speed: 1.0}\n";
  const std::string good = "{label: a, law: hertz, e_n: 0.5}";
  EXPECT_EQ(error_for("good", sphere, good), "");
  EXPECT_EQ(error_for("clamp", sphere, "{label: a, law: hertz, e_n: 0.5, end_of_contact: clamp}"),
            "");
  EXPECT_NE(
      error_for("law", sphere, "{label: a, law: hooke, e_n: 0.5}")
          .find("law.yaml: points[0].law: must be hertz or linear_spring_dashpot, got 'hooke'"),
      std::string::npos);
  EXPECT_NE(error_for("e0", sphere, "{label: a, law: hertz, e_n: 0}")
                .find("e0.yaml: points[0].e_n: must be in (0, 1], got 0"),
            std::string::npos);
  EXPECT_NE(error_for("end", sphere, "{label: a, law: hertz, e_n: 0.5, end_of_contact: stick}")
                .find("end.yaml: points[0].end_of_contact: must be pull or clamp, got 'stick'"),
            std::string::npos);
  EXPECT_NE(error_for("material", sphere, "{label: a, law: hertz, e_n: 0.5, material: steel}")
                .find("material.yaml: points[0].material: names no entry of settings.materials: "
                      "'steel'"),
            std::string::npos);
  EXPECT_NE(error_for("two_speeds", sphere + "  speeds: [1.0, 2.0]\n", good)
                .find("two_speeds.yaml: settings.speeds: give sphere.speed or speeds, not both"),
            std::string::npos);
  const std::string no_speed =
      "  sphere: {radius: 0.01, density: 2800.0, youngs_modulus: 4.8e10, poisson_ratio: 0.2}\n";
  EXPECT_NE(error_for("no_speed", no_speed, good).find("no_speed.yaml: settings.speeds: missing"),
            std::string::npos);
  EXPECT_NE(error_for("neg_speed", no_speed + "  speeds: [1.0, -2.0]\n", good)
                .find("neg_speed.yaml: settings.speeds[1]: must be > 0, got -2"),
            std::string::npos);
}
