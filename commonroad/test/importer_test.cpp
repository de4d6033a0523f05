#include "commonroad/importer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <string>

namespace mpcb::commonroad {
namespace {

const std::string kData = MPCB_COMMONROAD_DATA;

/// A small valid file: two lanelets in a row (1 → 2), one car, one planning problem. Pieces can
/// be replaced to make it invalid. Line numbers below count from the first line of this text.
struct SmallFile {
  std::string version = "2020a";
  std::string lanelet1_right = "<point><x>0</x><y>0</y></point><point><x>50</x><y>0</y></point>";
  std::string lanelet1_successor = "<successor ref=\"2\"/>";
  std::string obstacle_time0 = "0";
  std::string obstacle_states =
      "<state><position><point><x>11</x><y>1.75</y></point></position><orientation><exact>0</exact></orientation>"
      "<time><exact>1</exact></time><velocity><exact>10</exact></velocity></state>\n"
      "<state><position><point><x>12</x><y>1.75</y></point></position><orientation><exact>0</exact></orientation>"
      "<time><exact>2</exact></time><velocity><exact>10</exact></velocity></state>\n";
  std::string obstacle_x = "10";
  std::string goal = "<goalState><time><intervalStart>10</intervalStart><intervalEnd>20</intervalEnd></time></goalState>";
  std::string extra;

  std::string text() const {
    return "<?xml version=\"1.0\" ?>\n"
           "<commonRoad commonRoadVersion=\"" + version + "\" benchmarkID=\"ZAM_Test-1_1_T-1\" date=\"2020-01-01\" "
           "author=\"a\" affiliation=\"b\" source=\"c\" timeStepSize=\"0.1\">\n"
           "<lanelet id=\"1\">\n"
           "<leftBound><point><x>0</x><y>3.5</y></point><point><x>50</x><y>3.5</y></point></leftBound>\n"
           "<rightBound>" + lanelet1_right + "</rightBound>\n" +
           lanelet1_successor + "\n"
           "<laneletType>urban</laneletType>\n"
           "</lanelet>\n"
           "<lanelet id=\"2\">\n"
           "<leftBound><point><x>50</x><y>3.5</y></point><point><x>100</x><y>3.5</y></point></leftBound>\n"
           "<rightBound><point><x>50</x><y>0</y></point><point><x>100</x><y>0</y></point></rightBound>\n"
           "<predecessor ref=\"1\"/>\n"
           "<laneletType>urban</laneletType>\n"
           "</lanelet>\n" + extra +
           "<dynamicObstacle id=\"7\">\n"
           "<type>car</type><shape><rectangle><length>4.5</length><width>1.8</width></rectangle></shape>\n"
           "<initialState><position><point><x>" + obstacle_x + "</x><y>1.75</y></point></position>"
           "<orientation><exact>0</exact></orientation><time><exact>" + obstacle_time0 + "</exact></time>"
           "<velocity><exact>10</exact></velocity></initialState>\n"
           "<trajectory>\n" + obstacle_states + "</trajectory>\n"
           "</dynamicObstacle>\n"
           "<planningProblem id=\"9\">\n"
           "<initialState><position><point><x>2</x><y>1.75</y></point></position><orientation><exact>0</exact></orientation>"
           "<time><exact>0</exact></time><velocity><exact>5</exact></velocity><yawRate><exact>0</exact></yawRate>"
           "<slipAngle><exact>0</exact></slipAngle></initialState>\n" +
           goal + "\n"
           "</planningProblem>\n"
           "</commonRoad>\n";
  }
};

/// The words of the error message of importing `text`, or "" if it imports.
std::string error_of(const std::string& text) {
  try {
    import_text(text, "test.xml");
  } catch (const ImportError& e) {
    return e.what();
  }
  return "";
}

TEST(CommonRoadImporter, readsTheSmallFile) {
  const Scenario sc = import_text(SmallFile{}.text(), "test.xml");
  EXPECT_EQ(sc.lanelets.size(), 2u);
  EXPECT_EQ(sc.obstacles.size(), 1u);
  EXPECT_EQ(sc.obstacles[0].states.size(), 3u);
  EXPECT_EQ(sc.country, "ZAM");
  EXPECT_DOUBLE_EQ(sc.dt, 0.1);
  ASSERT_EQ(sc.problems.size(), 1u);
  EXPECT_EQ(sc.problems[0].goals[0].time.lo, 10);
  EXPECT_EQ(sc.problems[0].goals[0].time.hi, 20);
  EXPECT_TRUE(sc.warnings.empty()) << sc.warnings.front();
}

TEST(CommonRoadImporter, rejects2018bFiles) {
  SmallFile f;
  f.version = "2018b";
  EXPECT_EQ(error_of(f.text()), "test.xml:2: commonRoad: commonRoadVersion 2018b is the older, different layout; only 2020a is read");
}

TEST(CommonRoadImporter, rejectsABrokenSuccessorReference) {
  SmallFile f;
  f.lanelet1_successor = "<successor ref=\"5\"/>";
  EXPECT_EQ(error_of(f.text()), "test.xml:6: lanelet 1: <successor> names lanelet 5, which the file does not have");
}

TEST(CommonRoadImporter, rejectsUnequalBoundVertexCounts) {
  SmallFile f;
  f.lanelet1_right = "<point><x>0</x><y>0</y></point><point><x>25</x><y>0</y></point><point><x>50</x><y>0</y></point>";
  EXPECT_EQ(error_of(f.text()),
            "test.xml:3: lanelet 1: leftBound has 2 points, rightBound 3 (CommonRoad pairs them into the centre line)");
}

TEST(CommonRoadImporter, rejectsATrajectoryWithAGap) {
  SmallFile f;
  f.obstacle_states =
      "<state><position><point><x>11</x><y>1.75</y></point></position><orientation><exact>0</exact></orientation>"
      "<time><exact>1</exact></time></state>\n"
      "<state><position><point><x>13</x><y>1.75</y></point></position><orientation><exact>0</exact></orientation>"
      "<time><exact>3</exact></time></state>\n";
  EXPECT_EQ(error_of(f.text()),
            "test.xml:20: dynamicObstacle 7: trajectory state at step 3 follows step 1 (steps must be consecutive)");
}

TEST(CommonRoadImporter, rejectsNaNAndTextThatIsNoNumber) {
  SmallFile f;
  f.obstacle_x = "nan";
  EXPECT_EQ(error_of(f.text()), "test.xml:17: dynamicObstacle 7: <x> is not finite: 'nan'");
  f.obstacle_x = "ten";
  EXPECT_EQ(error_of(f.text()), "test.xml:17: dynamicObstacle 7: <x> is not a number: 'ten'");
}

TEST(CommonRoadImporter, rejectsMissingElementsAndDuplicateIds) {
  SmallFile f;
  f.goal = "";
  EXPECT_EQ(error_of(f.text()), "test.xml:23: planningProblem 9: missing <goalState>");
  SmallFile g;
  g.extra = "<trafficSign id=\"2\"><trafficSignElement><trafficSignID>274</trafficSignID>"
            "<additionalValue>13.9</additionalValue></trafficSignElement></trafficSign>\n";
  EXPECT_EQ(error_of(g.text()), "test.xml:15: trafficSign 2: id 2 is already used at line 9");
}

TEST(CommonRoadImporter, rejectsOccupancySetsAndBrokenGoalLanelets) {
  SmallFile f;
  f.goal = "<goalState><position><lanelet ref=\"3\"/></position><time><exact>5</exact></time></goalState>";
  EXPECT_EQ(error_of(f.text()), "test.xml:25: planningProblem 9: goal lanelet 3 is not in the file");
}

TEST(CommonRoadImporter, rejectsMalformedXmlWithItsLine) {
  std::string text = SmallFile{}.text();
  text.replace(text.find("</lanelet>"), 10, "</lanelot>");
  EXPECT_TRUE(error_of(text).rfind("test.xml:8: not well-formed XML", 0) == 0) << error_of(text);
}

TEST(CommonRoadImporter, acceptsALateEntryWithAWarning) {
  SmallFile f;
  f.obstacle_time0 = "4";
  f.obstacle_states =
      "<state><position><point><x>11</x><y>1.75</y></point></position><orientation><exact>0</exact></orientation>"
      "<time><exact>5</exact></time></state>\n";
  const Scenario sc = import_text(f.text(), "test.xml");
  EXPECT_EQ(sc.obstacles[0].first_step(), 4);
  EXPECT_EQ(sc.obstacles[0].last_step(), 5);
  ASSERT_EQ(sc.warnings.size(), 1u);
  EXPECT_EQ(sc.warnings[0], "test.xml:15: dynamicObstacle 7 enters late, at step 4 (outside the strict XSD; present from then on)");
}

TEST(CommonRoadImporter, readsGoalShapesAndIntervals) {
  SmallFile f;
  f.goal = "<goalState><position><rectangle><length>10</length><width>3</width><orientation>0.1</orientation>"
           "<center><x>80</x><y>1.75</y></center></rectangle><circle><radius>2</radius><center><x>90</x><y>1</y></center></circle>"
           "</position><time><intervalStart>10</intervalStart><intervalEnd>30</intervalEnd></time>"
           "<velocity><intervalStart>0</intervalStart><intervalEnd>3</intervalEnd></velocity>"
           "<orientation><intervalStart>-0.5</intervalStart><intervalEnd>0.5</intervalEnd></orientation></goalState>";
  const Scenario sc = import_text(f.text(), "test.xml");
  const GoalState& g = sc.problems[0].goals[0];
  ASSERT_EQ(g.position_shapes.size(), 2u);
  EXPECT_EQ(g.position_shapes[0].kind, ShapeElement::Kind::kRectangle);
  EXPECT_DOUBLE_EQ(g.position_shapes[0].center.x(), 80.0);
  EXPECT_EQ(g.position_shapes[1].kind, ShapeElement::Kind::kCircle);
  ASSERT_TRUE(g.velocity && g.orientation);
  EXPECT_DOUBLE_EQ(g.velocity->hi, 3.0);
  EXPECT_DOUBLE_EQ(g.orientation->lo, -0.5);
}

TEST(CommonRoadImporter, rejectsAFileThatCannotBeRead) {
  try {
    import_file(kData + "/no_such_file.xml");
    FAIL();
  } catch (const ImportError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_file.xml: cannot be read"), std::string::npos);
  }
}

// The figures of data/README.md.
TEST(CommonRoadImporter, fraAngletFigures) {
  const Scenario sc = import_file(kData + "/FRA_Anglet-1_1_T-1.xml");
  EXPECT_EQ(sc.country, "FRA");
  EXPECT_EQ(sc.lanelets.size(), 20u);
  EXPECT_EQ(std::count_if(sc.lanelets.begin(), sc.lanelets.end(), [](const CrLanelet& l) {
              return l.adjacent_left && !l.adjacent_left->same_direction;
            }), 20);
  EXPECT_EQ(sc.signs.size(), 2u);
  ASSERT_TRUE(sc.signs[0].speed_limit());
  EXPECT_NEAR(*sc.signs[0].speed_limit(), 13.889, 1e-3);
  EXPECT_EQ(sc.lights.size(), 0u);
  EXPECT_EQ(sc.intersections, 1);
  EXPECT_EQ(sc.obstacles.size(), 8u);
  EXPECT_EQ(sc.last_recorded_step(), 33);
  ASSERT_EQ(sc.problems.size(), 1u);
  const PlanningProblem& p = sc.problems[0];
  EXPECT_DOUBLE_EQ(p.initial.position.x(), 428.76203);
  EXPECT_DOUBLE_EQ(p.initial.orientation, -2.9917349);
  EXPECT_DOUBLE_EQ(p.goals[0].time.lo, 33);
  EXPECT_FALSE(p.goals[0].has_position());
}

TEST(CommonRoadImporter, usaPeachFigures) {
  const Scenario sc = import_file(kData + "/USA_Peach-4_8_T-1.xml");
  EXPECT_EQ(sc.lanelets.size(), 79u);
  EXPECT_EQ(std::count_if(sc.lanelets.begin(), sc.lanelets.end(), [](const CrLanelet& l) { return l.stop_line.has_value(); }), 13);
  EXPECT_EQ(sc.signs.size(), 79u);
  EXPECT_EQ(sc.lights.size(), 4u);
  EXPECT_EQ(sc.obstacles.size(), 9u);
  std::vector<int> early;
  for (const Obstacle& o : sc.obstacles) {
    if (o.last_step() < 60) early.push_back(o.last_step());
  }
  std::sort(early.begin(), early.end());
  EXPECT_EQ(early, (std::vector<int>{2, 9, 20, 28}));
  const TrafficLight* light = sc.find_light(43918);
  ASSERT_TRUE(light);
  EXPECT_EQ(light->color_at(0), "yellow");
  EXPECT_EQ(light->color_at(19), "yellow");
  EXPECT_EQ(light->color_at(20), "red");
  EXPECT_EQ(light->color_at(589), "red");
  EXPECT_EQ(light->color_at(590), "green");
  const GoalState& g = sc.problems.at(0).goals.at(0);
  EXPECT_EQ(sc.problems[0].id, 603);
  EXPECT_EQ(g.position_lanelets, (std::vector<int>{43616, 43482, 43474, 43478}));
  EXPECT_EQ(g.time.lo, 52);
}

TEST(CommonRoadImporter, argCarcaranaFigures) {
  const Scenario sc = import_file(kData + "/ARG_Carcarana-4_5_T-1.xml");
  EXPECT_EQ(sc.lanelets.size(), 368u);
  EXPECT_EQ(sc.signs.size(), 18u);
  EXPECT_EQ(sc.intersections, 24);
  EXPECT_EQ(sc.obstacles.size(), 8u);
  EXPECT_EQ(std::count_if(sc.obstacles.begin(), sc.obstacles.end(), [](const Obstacle& o) { return o.type == "truck"; }), 2);
  EXPECT_EQ(sc.problems.at(0).initial.position.y(), -413.6068);
}

}  // namespace
}  // namespace mpcb::commonroad
