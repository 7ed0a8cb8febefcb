// ISO-MME channel codes (ISO/TS 13499) of legsim channels, and the channel files written.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/Error.h"
#include "core/Simulation.h"
#include "injury/IsoMme.h"
#include "input/Scenario.h"

using namespace legsim;

TEST(IsoMme, CodesOfTheLoadCellsKneeLigamentsAndImpactor) {
  // Test object D (the human model), position 0, main location, fine locations (side, section or
  // ligament, VH = 50th-percentile human male), dimension, direction, filter class 0 (unfiltered).
  EXPECT_EQ(isoMmeCode("right.femur.upper.axial_force"), "D0FEMRRIUPVHFOZ0");
  EXPECT_EQ(isoMmeCode("left.femur.lower.bending_moment"), "D0FEMRLELOVHMOR0");
  EXPECT_EQ(isoMmeCode("left.tibia.upper.shear_ap"), "D0TIBILEUPVHFOX0");
  EXPECT_EQ(isoMmeCode("right.tibia.lower.torsion"), "D0TIBIRILOVHMOZ0");
  EXPECT_EQ(isoMmeCode("right.femur.section_07.axial_force"), "D0FEMRRI07VHFOZ0");
  EXPECT_EQ(isoMmeCode("left.femur.section_16.bending_moment"), "D0FEMRLE16VHMOR0");
  EXPECT_EQ(isoMmeCode("right.knee.shear_displacement"), "D0KNEERI00VHDSY0");
  EXPECT_EQ(isoMmeCode("left.knee.bending_angle"), "D0KNEELE00VHANX0");
  EXPECT_EQ(isoMmeCode("right.ACL.force"), "D0KNEEACRIVHFO00");
  EXPECT_EQ(isoMmeCode("left.MCL.max_elongation"), "D0KNEEMCLEVHDS00");
  EXPECT_EQ(isoMmeCode("impactor.force"), "H0IMPA000000FOR0");
  for (const char* none : {"right.tibia.section_01.axial_force", "right.femur.middle.axial_force",
                           "right.PT.force", "energy.kinetic", "right.femur.section_1.axial_force",
                           "right.knee.nothing", "right.foot.x"})
    EXPECT_EQ(isoMmeCode(none), "") << none;
}

TEST(IsoMme, CodesOfAShippedScenarioAreSixteenCharactersAndUnique) {
  auto model = loadScenarioFile("pedestrian_below_knee_passive");
  Simulation sim(*model);
  std::set<std::string> codes;
  int mapped = 0;
  for (int c = 0; c < sim.recorder().size(); ++c) {
    std::string code = isoMmeCode(sim.recorder().spec(c).name);
    if (code.empty()) continue;
    ++mapped;
    EXPECT_EQ(code.size(), 16u) << code;
    EXPECT_TRUE(codes.insert(code).second) << "duplicate " << code;
  }
  // One leg: 4 ligaments x 3, 5 knee measures, 4 load cells x 5, 16 sections x 2; the impactor 2.
  EXPECT_EQ(mapped, 12 + 5 + 20 + 32 + 2);
}

TEST(IsoMme, WritesChannelFilesWithHeaderAndSamples) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "legsim_mme";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "channels.csv")
      << "time [s],impactor.force [N],right.femur.upper.bending_moment [N*m],energy.kinetic [J]\n"
         "0,0,1,5\n0.001,10,2,5\n0.002,20,3,5\n0.0025,25,3.5,5\n";
  EXPECT_EQ(writeIsoMme((dir / "channels.csv").string(), (dir / "out").string(), "T1"), 2);
  std::ifstream chn(dir / "out" / "Channel" / "T1.chn"), ch(dir / "out" / "Channel" / "T1.002");
  std::string chnText(std::istreambuf_iterator<char>(chn), {}),
      chText(std::istreambuf_iterator<char>(ch), {});
  EXPECT_NE(chnText.find("Number of channels          :2"), std::string::npos) << chnText;
  EXPECT_NE(chnText.find("Name of channel 001         :H0IMPA000000FOR0 / impactor.force"),
            std::string::npos);
  // The last row (2.5 ms) falls between two output intervals: three evenly spaced samples.
  for (const char* s :
       {"Channel code                :D0FEMRRIUPVHMOR0", "Unit                        :Nm",
        "Sampling interval           :0.001", "Number of samples           :3", "\n1\n2\n3\n"})
    EXPECT_NE(chText.find(s), std::string::npos) << s << "\n" << chText;
  EXPECT_TRUE(fs::exists(dir / "out" / "T1.mme"));
  std::ofstream(dir / "uneven.csv")
      << "time [s],impactor.force [N]\n0,0\n0.001,1\n0.003,2\n0.004,3\n";
  try {
    writeIsoMme((dir / "uneven.csv").string(), (dir / "out2").string(), "T2");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("uneven.csv: the time column is not evenly spaced (row 3)"),
        std::string::npos)
        << e.what();
  }
}

TEST(IsoMme, ExportCommand) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "legsim_mme_cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "channels.csv") << "time [s],impactor.force [N]\n0,0\n0.001,1\n0.002,2\n";
  auto run = [&](const std::string& args) {
    return WEXITSTATUS(std::system(
        (std::string(LEGSIM_BINARY) + " export-mme " + args + " > /dev/null 2>&1").c_str()));
  };
  EXPECT_EQ(run((dir / "channels.csv").string() + " --out " + (dir / "mme").string()), 0);
  EXPECT_TRUE(fs::exists(dir / "mme" / "Channel" / "LEGSIM.001"));
  EXPECT_EQ(run((dir / "none.csv").string() + " --out " + (dir / "mme2").string()), 2);
}
