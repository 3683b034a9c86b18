// Every built-in marker-set map (issue 9) on a made take of that set: the set is recognised
// from its own marker names (also with a subject prefix), the rows a full or partial body
// allows are given (the others grey and NaN), and the angles of one frame agree with an
// independent computation written here from the documented rules (Davis pelvis, Bell et al.
// hip centres, mid-points of epicondyles and malleoli, the shoulder 50 mm below the acromion).
#include "MocapTakeView.h"
#include "MocapTestSupport.h"
#include "vtkMocapMotionIndex.h"
#ifdef MOCAP_HAVE_C3D_READER
#include "MocapTestRead.h"
#include "vtkMocapC3DReader.h"
#endif
#include "vtkMocapTake.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace
{
using V = Eigen::Vector3d;

// Landmarks of one subject standing at frame 0 (mm, Y up, facing +Z, so +X is the subject's
// left): left arm hanging, right arm raised 30 degrees sideways, left leg 20 degrees forward.
enum Mark
{
  LASIS, RASIS, LPSIS, RPSIS, SACRUM, C7, T10, CLAV, STRN, LSHO, RSHO,
  LELBL, LELBM, RELBL, RELBM, LWRR, LWRU, RWRR, RWRU, LWRI, RWRI,
  LKNEL, LKNEM, RKNEL, RKNEM, LANKL, LANKM, RANKL, RANKM, LHEE, RHEE, LGT, RGT, HEAD,
  MarkCount
};

std::vector<V> Subject()
{
  std::vector<V> p(MarkCount);
  p[LASIS] = { 120, 1000, 60 };
  p[RASIS] = { -120, 1000, 60 };
  p[LPSIS] = { 50, 1020, -100 };
  p[RPSIS] = { -50, 1020, -100 };
  p[SACRUM] = { 0, 1020, -110 };
  p[C7] = { 0, 1450, -80 };
  p[T10] = { 0, 1250, -120 };
  p[CLAV] = { 0, 1430, 60 };
  p[STRN] = { 0, 1280, 100 };
  p[LSHO] = { 180, 1450, 0 };
  p[RSHO] = { -180, 1450, 0 };
  const V le(180, 1150, 0);
  const V re = V(-180, 1400, 0) + 300.0 * V(-std::sin(M_PI / 6), -std::cos(M_PI / 6), 0);
  const V rw = V(-180, 1400, 0) + 550.0 * V(-std::sin(M_PI / 6), -std::cos(M_PI / 6), 0);
  p[LELBL] = le + V(30, 0, 0);
  p[LELBM] = le - V(30, 0, 0);
  p[RELBL] = re + V(0, 0, 30);
  p[RELBM] = re - V(0, 0, 30);
  p[LWRR] = V(180, 900, 0) + V(10, 0, 25);
  p[LWRU] = V(180, 900, 0) - V(10, 0, 25);
  p[RWRR] = rw + V(0, 0, 25);
  p[RWRU] = rw - V(0, 0, 25);
  p[LWRI] = V(190, 900, 5);
  p[RWRI] = rw + V(0, 0, 5);
  p[LKNEL] = { 150, 560, 160 };
  p[LKNEM] = { 70, 560, 160 };
  p[RKNEL] = { -140, 550, 40 };
  p[RKNEM] = { -60, 550, 40 };
  p[LANKL] = { 135, 110, 300 };
  p[LANKM] = { 75, 110, 300 };
  p[RANKL] = { -130, 100, 0 };
  p[RANKM] = { -70, 100, 0 };
  p[LHEE] = { 100, 50, 240 };
  p[RHEE] = { -100, 50, -60 };
  p[LGT] = { 170, 900, 0 };
  p[RGT] = { -170, 900, 0 };
  p[HEAD] = { 0, 1650, 0 };
  return p;
}

struct SetCase
{
  const char* Map;
  std::vector<std::pair<Mark, const char*>> Names; // the set's own spelling of each landmark
  std::vector<std::string> Rows;                   // the rows the take must give
};

const std::vector<std::string> AllRows{ "RightHand", "LeftHand", "RightElbow", "LeftElbow",
  "Waist", "RightKnee", "LeftKnee", "RightFoot", "LeftFoot" };
const std::vector<std::string> LowerRows{ "Waist", "RightKnee", "LeftKnee", "RightFoot",
  "LeftFoot" };

const std::vector<SetCase>& Cases()
{
  static const std::vector<SetCase> cases = {
    { "plug-in-gait",
      { { LASIS, "LASI" }, { RASIS, "RASI" }, { LPSIS, "LPSI" }, { RPSIS, "RPSI" },
        { C7, "C7" }, { T10, "T10" }, { CLAV, "CLAV" }, { STRN, "STRN" }, { LSHO, "LSHO" },
        { RSHO, "RSHO" }, { LELBL, "LELB" }, { RELBL, "RELB" }, { LWRR, "LWRA" },
        { LWRU, "LWRB" }, { RWRR, "RWRA" }, { RWRU, "RWRB" }, { LKNEL, "LKNE" },
        { RKNEL, "RKNE" }, { LANKL, "LANK" }, { RANKL, "RANK" }, { LHEE, "LHEE" },
        { RHEE, "RHEE" }, { HEAD, "LFHD" } },
      AllRows },
    { "plug-in-gait", // the lower-body model: exactly the five lower rows
      { { LASIS, "LASI" }, { RASIS, "RASI" }, { SACRUM, "SACR" }, { LKNEL, "LKNE" },
        { RKNEL, "RKNE" }, { LANKL, "LANK" }, { RANKL, "RANK" }, { LHEE, "LHEE" },
        { RHEE, "RHEE" } },
      LowerRows },
    { "helen-hayes",
      { { LASIS, "LASI" }, { RASIS, "RASI" }, { SACRUM, "VSAC" }, { LSHO, "LSHO" },
        { RSHO, "RSHO" }, { LELBL, "LELB" }, { RELBL, "RELB" }, { LWRI, "LWRI" },
        { RWRI, "RWRI" }, { LKNEL, "LKNE" }, { RKNEL, "RKNE" }, { LANKL, "LANK" },
        { RANKL, "RANK" }, { LHEE, "LHEE" }, { RHEE, "RHEE" }, { HEAD, "THEA" } },
      AllRows },
    { "cleveland",
      { { LASIS, "L.ASIS" }, { RASIS, "R.ASIS" }, { SACRUM, "V.Sacral" }, { LKNEL, "L.Knee" },
        { LKNEM, "L.Knee.Medial" }, { RKNEL, "R.Knee" }, { RKNEM, "R.Knee.Medial" },
        { LANKL, "L.Ankle" }, { LANKM, "L.Ankle.Medial" }, { RANKL, "R.Ankle" },
        { RANKM, "R.Ankle.Medial" }, { LHEE, "L.Heel" }, { RHEE, "R.Heel" } },
      LowerRows },
    { "cleveland", // Motion Analysis dotted labels with arms (BTKData's Gait.trc spellings)
      { { LASIS, "L.ASIS" }, { RASIS, "R.ASIS" },
        { SACRUM, "V.Sacral" }, { LSHO, "L.Shoulder" }, { RSHO, "R.Shoulder" },
        { LELBL, "L.Elbow" }, { RELBL, "R.Elbow" }, { LWRI, "L.Wrist" }, { RWRI, "R.Wrist" },
        { LKNEL, "L.Knee" }, { LKNEM, "L.Knee.Medial" }, { RKNEL, "R.Knee" },
        { RKNEM, "R.Knee.Medial" }, { LANKL, "L.Ankle" }, { LANKM, "L.Ankle.Medial" },
        { RANKL, "R.Ankle" }, { RANKM, "R.Ankle.Medial" }, { LHEE, "L.Heel" },
        { RHEE, "R.Heel" } },
      AllRows },
    { "cleveland", // the side written out, as the Visual3D wiki's LEFT.KNEE.LATERAL example
      { { LASIS, "LEFT.ASIS" }, { RASIS, "RIGHT.ASIS" }, { SACRUM, "V.Sacral" },
        { LKNEL, "LEFT.KNEE.LATERAL" }, { LKNEM, "LEFT.KNEE.MEDIAL" },
        { RKNEL, "RIGHT.KNEE.LATERAL" }, { RKNEM, "RIGHT.KNEE.MEDIAL" },
        { LANKL, "LEFT.ANKLE.LATERAL" }, { LANKM, "LEFT.ANKLE.MEDIAL" },
        { RANKL, "RIGHT.ANKLE.LATERAL" }, { RANKM, "RIGHT.ANKLE.MEDIAL" } },
      LowerRows },
    { "cast",
      { { LASIS, "LASIS" }, { RASIS, "RASIS" }, { LPSIS, "LPSIS" }, { RPSIS, "RPSIS" },
        { LGT, "LGT" }, { RGT, "RGT" }, { LKNEL, "LLE" }, { LKNEM, "LME" }, { RKNEL, "RLE" },
        { RKNEM, "RME" }, { LANKL, "LLM" }, { LANKM, "LMM" }, { RANKL, "RLM" },
        { RANKM, "RMM" }, { LHEE, "LCA" }, { RHEE, "RCA" } },
      LowerRows },
    { "codamotion",
      { { LASIS, "L.ASIS" }, { RASIS, "R.ASIS" }, { LPSIS, "L.PSIS" }, { RPSIS, "R.PSIS" },
        { SACRUM, "Sacrum" }, { C7, "C7" }, { LSHO, "L.Shoulder" }, { RSHO, "R.Shoulder" },
        { LELBL, "L.Elbow" }, { RELBL, "R.Elbow" }, { LWRI, "L.Wrist" }, { RWRI, "R.Wrist" },
        { LKNEL, "L.Knee" }, { RKNEL, "R.Knee" }, { LANKL, "L.Ankle" }, { RANKL, "R.Ankle" },
        { LHEE, "L.Heel" }, { RHEE, "R.Heel" } },
      AllRows },
    { "codamotion", // exactly the CX1 User Guide's bilateral segmental gait names (p. 60)
      { { LASIS, "L.ASIS" }, { RASIS, "R.ASIS" }, { LPSIS, "L.PSIS" }, { RPSIS, "R.PSIS" },
        { LKNEL, "L.Knee" }, { RKNEL, "R.Knee" }, { LANKL, "L.Ankle" }, { RANKL, "R.Ankle" },
        { LHEE, "L.Heel" }, { RHEE, "R.Heel" } },
      LowerRows },
    { "bts",
      { { LASIS, "l asis" }, { RASIS, "r asis" }, { SACRUM, "sacrum" }, { C7, "c7" },
        { LSHO, "l should" }, { RSHO, "r should" }, { LKNEL, "l knee 1" },
        { RKNEL, "r knee 1" }, { LANKL, "l mall" }, { RANKL, "r mall" }, { LHEE, "l heel" },
        { RHEE, "r heel" } },
      LowerRows },
    { "bts", // the labels of public code reading BTS TDF files of a lab's running protocol
      { { LASIS, "l asis" }, { RASIS, "r asis" }, { SACRUM, "sacrum" }, { C7, "c7" },
        { LSHO, "l should" }, { RSHO, "r should" }, { LELBL, "l elb" }, { RELBL, "r elb" },
        { LWRI, "l wri" }, { RWRI, "r wri" }, { LKNEL, "l knee" }, { LKNEM, "l knee m" },
        { RKNEL, "r knee" }, { RKNEM, "r knee m" }, { LANKL, "l mall" },
        { LANKM, "l mall m" }, { RANKL, "r mall" }, { RANKM, "r mall m" },
        { LHEE, "l heel" }, { RHEE, "r heel" } },
      AllRows },
    { "codamotion", // the CX1 User Guide's segment reference points (p. 73)
      { { LASIS, "L.Asis" }, { RASIS, "R.Asis" }, { SACRUM, "Sacrum" },
        { LKNEL, "L.LatKnee" }, { LKNEM, "L.MedKnee" }, { RKNEL, "R.LatKnee" },
        { RKNEM, "R.MedKnee" }, { LANKL, "L.LatAnkle" }, { LANKM, "L.MedAnkle" },
        { RANKL, "R.LatAnkle" }, { RANKM, "R.MedAnkle" }, { LHEE, "L.Heel" },
        { RHEE, "R.Heel" } },
      LowerRows },
    { "qualisys-isb",
      { { LASIS, "L_IAS" }, { RASIS, "R_IAS" }, { LPSIS, "L_IPS" }, { RPSIS, "R_IPS" },
        { CLAV, "SNJ" }, { STRN, "SXS" }, { C7, "CV7" }, { T10, "TV8" }, { LSHO, "L_SAJ" },
        { RSHO, "R_SAJ" }, { LELBL, "L_HLE" }, { LELBM, "L_HME" }, { RELBL, "R_HLE" },
        { RELBM, "R_HME" }, { LWRR, "L_RSP" }, { LWRU, "L_UHE" }, { RWRR, "R_RSP" },
        { RWRU, "R_UHE" }, { LGT, "L_FTC" }, { RGT, "R_FTC" }, { LKNEL, "L_FLE" },
        { LKNEM, "L_FME" }, { RKNEL, "R_FLE" }, { RKNEM, "R_FME" }, { LANKL, "L_FAL" },
        { LANKM, "L_TAM" }, { RANKL, "R_FAL" }, { RANKM, "R_TAM" }, { LHEE, "L_FCC" },
        { RHEE, "R_FCC" }, { HEAD, "L_HDF" } },
      AllRows },
    { "opensim-gait2354",
      { { LASIS, "L.ASIS" }, { RASIS, "R.ASIS" }, { SACRUM, "V.Sacral" }, { CLAV, "Sternum" },
        { LSHO, "L.Acromium" }, { RSHO, "R.Acromium" }, { LELBL, "L.Elbow" },
        { RELBL, "R.Elbow" }, { LWRR, "L.Wrist.Lat" }, { LWRU, "L.Wrist.Med" },
        { RWRR, "R.Wrist.Lat" }, { RWRU, "R.Wrist.Med" }, { LKNEL, "L.Knee.Lat" },
        { LKNEM, "L.Knee.Med" }, { RKNEL, "R.Knee.Lat" }, { RKNEM, "R.Knee.Med" },
        { LANKL, "L.Ankle.Lat" }, { LANKM, "L.Ankle.Med" }, { RANKL, "R.Ankle.Lat" },
        { RANKM, "R.Ankle.Med" }, { LHEE, "L.Heel" }, { RHEE, "R.Heel" }, { HEAD, "Top.Head" } },
      AllRows },
    { "opensim-rajagopal",
      { { LASIS, "LASI" }, { RASIS, "RASI" }, { LPSIS, "LPSI" }, { RPSIS, "RPSI" },
        { C7, "C7" }, { CLAV, "CLAV" }, { LSHO, "LACR" }, { RSHO, "RACR" }, { LELBL, "LLEL" },
        { LELBM, "LMEL" }, { RELBL, "RLEL" }, { RELBM, "RMEL" }, { LWRR, "LFAradius" },
        { LWRU, "LFAulna" }, { RWRR, "RFAradius" }, { RWRU, "RFAulna" }, { LKNEL, "LLFC" },
        { LKNEM, "LMFC" }, { RKNEL, "RLFC" }, { RKNEM, "RMFC" }, { LANKL, "LLMAL" },
        { LANKM, "LMMAL" }, { RANKL, "RLMAL" }, { RANKM, "RMMAL" }, { LHEE, "LCAL" },
        { RHEE, "RCAL" } },
      AllRows },
    { "opensim-hamner",
      { { LASIS, "L.ASIS" }, { RASIS, "R.ASIS" }, { SACRUM, "V.Sacral" }, { C7, "C7" },
        { T10, "T10" }, { CLAV, "Clavicle" }, { STRN, "Sternum" }, { LSHO, "L.Acromium" },
        { RSHO, "R.Acromium" }, { LELBL, "L.Elbow" }, { LELBM, "LMEL" }, { RELBL, "R.Elbow" },
        { RELBM, "RMEL" }, { LWRR, "L.Wrist.Lat" }, { LWRU, "L.Wrist.Med" },
        { RWRR, "R.Wrist.Lat" }, { RWRU, "R.Wrist.Med" }, { LKNEL, "L.Knee.Lat" },
        { LKNEM, "L.Knee.Med" }, { RKNEL, "R.Knee.Lat" }, { RKNEM, "R.Knee.Med" },
        { LANKL, "L.Ankle.Lat" }, { LANKM, "L.Ankle.Med" }, { RANKL, "R.Ankle.Lat" },
        { RANKM, "R.Ankle.Med" }, { LHEE, "L.Heel" }, { RHEE, "R.Heel" } },
      AllRows },
    { "motek-hbm",
      { { LASIS, "LASIS" }, { RASIS, "RASIS" }, { LPSIS, "LPSIS" }, { RPSIS, "RPSIS" },
        { LGT, "LGTRO" }, { RGT, "RGTRO" }, { C7, "C7" }, { T10, "T10" }, { CLAV, "CLAV" },
        { STRN, "XIPH" }, { LSHO, "LSHO" }, { RSHO, "RSHO" }, { LELBL, "LLEE" },
        { LELBM, "LMEE" }, { RELBL, "RLEE" }, { RELBM, "RMEE" }, { LWRR, "LRSP" },
        { LWRU, "LUSP" }, { RWRR, "RRSP" }, { RWRU, "RUSP" }, { LKNEL, "LLEK" },
        { LKNEM, "LMEK" }, { RKNEL, "RLEK" }, { RKNEM, "RMEK" }, { LANKL, "LLM" },
        { LANKM, "LMM" }, { RANKL, "RLM" }, { RANKM, "RMM" }, { LHEE, "LHEE" },
        { RHEE, "RHEE" } },
      AllRows },
    { "motek-hbm", // the HBM list as keenon/nimblephysics data/osim/MarkersCheatSheet.md has it
      { { LASIS, "LASIS" }, { RASIS, "RASIS" }, { LPSIS, "LPSIS" }, { RPSIS, "RPSIS" },
        { LGT, "LGTRO" }, { RGT, "RGTRO" }, { C7, "C7" }, { T10, "T10" }, { STRN, "XYPH" },
        { LSHO, "LSHO" }, { RSHO, "RSHO" }, { LELBL, "LLEE" }, { LELBM, "LMEE" },
        { RELBL, "RLEE" }, { RELBM, "RMEE" }, { LWRR, "LLW" }, { LWRU, "LMW" },
        { RWRR, "RLW" }, { RWRU, "RMW" }, { LKNEL, "LLEK" }, { RKNEL, "RLEK" },
        { LANKL, "LLM" }, { RANKL, "RLM" }, { LHEE, "LHEE" }, { RHEE, "RHEE" },
        { HEAD, "THEAD" } },
      AllRows },
    { "qualisys-isb", // ISB names without separators (koonyook/rris40 markers.md, RRIS40)
      { { LASIS, "LASIS" }, { RASIS, "RASIS" }, { LPSIS, "LPSIS" }, { RPSIS, "RPSIS" },
        { CLAV, "STER" }, { STRN, "XPRO" }, { C7, "C7" }, { T10, "T10" }, { LSHO, "LACR" },
        { RSHO, "RACR" }, { LELBL, "LHLE" }, { LELBM, "LHME" }, { RELBL, "RHLE" },
        { RELBM, "RHME" }, { LWRR, "LRSP" }, { LWRU, "LUSP" }, { RWRR, "RRSP" },
        { RWRU, "RUSP" }, { LKNEL, "LFLE" }, { LKNEM, "LFME" }, { RKNEL, "RFLE" },
        { RKNEM, "RFME" }, { LANKL, "LFAL" }, { LANKM, "LTAM" }, { RANKL, "RFAL" },
        { RANKM, "RTAM" }, { LHEE, "LFCC" }, { RHEE, "RFCC" }, { HEAD, "RTEMP" } },
      AllRows },
    { "visual3d",
      { { LASIS, "LASIS" }, { RASIS, "RASIS" }, { LPSIS, "LPSIS" }, { RPSIS, "RPSIS" },
        { LGT, "LGTR" }, { RGT, "RGTR" }, { LKNEL, "LLKN" }, { LKNEM, "LMKN" },
        { RKNEL, "RLKN" }, { RKNEM, "RMKN" }, { LANKL, "LLAN" }, { LANKM, "LMAN" },
        { RANKL, "RLAN" }, { RANKM, "RMAN" }, { LHEE, "LHEEL" }, { RHEE, "RHEEL" } },
      LowerRows },
    { "qualisys-isb", // one arm with unsided labels (ezc3d's Vicon.c3d spellings): the right
      { { LASIS, "ASISl" }, { RASIS, "ASISr" }, { LPSIS, "PSISl" }, { RPSIS, "PSISr" },
        { CLAV, "STER" }, { STRN, "XIPH" }, { T10, "T10" }, { RSHO, "ACRO_tip" },
        { RELBL, "EPICl" }, { RELBM, "EPICm" }, { RWRR, "STYLr" }, { RWRU, "STYLu" } },
      { "Waist", "RightElbow", "RightHand" } },
    { "qualisys-isb", // the same names on the left arm
      { { LASIS, "ASISl" }, { RASIS, "ASISr" }, { LPSIS, "PSISl" }, { RPSIS, "PSISr" },
        { CLAV, "STER" }, { STRN, "XIPH" }, { T10, "T10" }, { LSHO, "ACRO_tip" },
        { LELBL, "EPICl" }, { LELBM, "EPICm" }, { LWRR, "STYLr" }, { LWRU, "STYLu" } },
      { "Waist", "LeftElbow", "LeftHand" } },
    { "visual3d", // the Visual3D wiki's landmark example names (LLK, LMK, LLA, LMA)
      { { LASIS, "LASI" }, { RASIS, "RASI" }, { LPSIS, "LPSI" }, { RPSIS, "RPSI" },
        { LKNEL, "LLK" }, { LKNEM, "LMK" }, { RKNEL, "RLK" }, { RKNEM, "RMK" },
        { LANKL, "LLA" }, { LANKM, "LMA" }, { RANKL, "RLA" }, { RANKM, "RMA" } },
      LowerRows },
  };
  return cases;
}

vtkSmartPointer<vtkPolyData> MakeTake(const SetCase& c, const std::string& prefix)
{
  const auto p = Subject();
  auto take = vtkSmartPointer<vtkPolyData>::New();
  const int J = static_cast<int>(c.Names.size());
  vtkMocapTake::Initialize(take, 1, J, false);
  for (int j = 0; j < J; ++j)
  {
    vtkMocapTake::SetJoint(take, j, prefix + c.Names[j].second, -1);
    take->GetPoints()->SetPoint(j, p[c.Names[j].first].data());
  }
  vtkMocapTake::SetFrameRate(take, 100);
  vtkMocapTake::SetUnits(take, "mm");
  vtkMocapTake::SetUpAxis(take, "Y");
  return take;
}

// ----- the independent computation, from Documentation/BodyModel.md's rules ---------------

double Asin(double s)
{
  return std::asin(std::max(-1.0, std::min(1.0, s))) * 180.0 / M_PI;
}

std::map<std::string, double> Expected(const SetCase& c)
{
  const auto p = Subject();
  std::map<Mark, bool> has;
  for (const auto& n : c.Names)
  {
    has[n.first] = true;
  }
  auto mid = [&](Mark a, Mark b) { return 0.5 * (p[a] + p[b]); };
  const V up(0, 1, 0);
  // Pelvis: x RASIS -> LASIS; z from the posterior markers to mid-ASIS, orthogonal to x.
  const V x = (p[LASIS] - p[RASIS]).normalized();
  V z;
  bool tilt = true;
  if (has[LPSIS] && has[RPSIS])
  {
    z = mid(LASIS, RASIS) - mid(LPSIS, RPSIS);
  }
  else if (has[SACRUM])
  {
    z = mid(LASIS, RASIS) - p[SACRUM];
  }
  else
  {
    z = x.cross(up);
    tilt = false;
  }
  z = (z - z.dot(x) * x).normalized();
  const V y = z.cross(x);
  std::map<std::string, double> out;
  if (tilt)
  {
    out["Waist"] = Asin(z.dot(up));
  }
  const double width = (p[LASIS] - p[RASIS]).norm();
  for (bool right : { true, false })
  {
    const double side = right ? -1.0 : 1.0;
    const V hip = mid(LASIS, RASIS) + width * (side * 0.36 * x - 0.30 * y - 0.22 * z);
    const Mark kl = right ? RKNEL : LKNEL, km = right ? RKNEM : LKNEM;
    const Mark al = right ? RANKL : LANKL, am = right ? RANKM : LANKM;
    const V knee = has[km] ? mid(kl, km) : p[kl];
    const V foot = has[am] ? mid(al, am) : p[al];
    const std::string s = right ? "Right" : "Left";
    out[s + "Knee"] = Asin((knee - hip).normalized().dot(x));
    out[s + "Foot"] = Asin((foot - hip).normalized().dot(x));
  }
  // Thorax: Plug-in-Gait with all four markers, else the sternum or spine, else the shoulders
  // over the pelvis.
  V tx, ty;
  if (has[C7] && has[T10] && has[CLAV] && has[STRN])
  {
    ty = (mid(C7, CLAV) - mid(T10, STRN)).normalized();
    V tz = mid(CLAV, STRN) - mid(C7, T10);
    tz = (tz - tz.dot(ty) * ty).normalized();
    tx = ty.cross(tz);
  }
  else if (has[CLAV] && has[STRN] && (has[C7] || has[T10]))
  {
    // Up the sternum, forward from the posterior marker(s).
    ty = (p[CLAV] - p[STRN]).normalized();
    V post = V::Zero();
    int n = 0;
    for (Mark m : { C7, T10 })
    {
      if (has[m])
      {
        post += p[m];
        ++n;
      }
    }
    V tz = mid(CLAV, STRN) - post / n;
    tz = (tz - tz.dot(ty) * ty).normalized();
    tx = ty.cross(tz);
  }
  else if (has[C7] && has[T10] && (has[CLAV] != has[STRN]))
  {
    // Up the spine, forward to the one anterior marker.
    ty = (p[C7] - p[T10]).normalized();
    V tz = p[has[CLAV] ? CLAV : STRN] - mid(C7, T10);
    tz = (tz - tz.dot(ty) * ty).normalized();
    tx = ty.cross(tz);
  }
  else if (has[LSHO] && has[RSHO])
  {
    V bottom = V::Zero();
    int n = 0;
    for (Mark m : { LASIS, RASIS, LPSIS, RPSIS, SACRUM })
    {
      if (has[m] && !(m == SACRUM && has[LPSIS] && has[RPSIS]))
      {
        bottom += p[m];
        ++n;
      }
    }
    ty = (mid(LSHO, RSHO) - bottom / n).normalized();
    tx = p[LSHO] - p[RSHO];
    tx = (tx - tx.dot(ty) * ty).normalized();
  }
  else
  {
    return out;
  }
  for (bool right : { true, false })
  {
    const V shoulder = p[right ? RSHO : LSHO] - 50.0 * ty;
    const Mark el = right ? RELBL : LELBL, em = right ? RELBM : LELBM;
    const Mark wr = right ? RWRR : LWRR, wu = right ? RWRU : LWRU, wi = right ? RWRI : LWRI;
    if (!has[el])
    {
      continue;
    }
    const V elbow = has[em] ? mid(el, em) : p[el];
    const V hand = has[wr] ? mid(wr, wu) : p[wi];
    const std::string s = right ? "Right" : "Left";
    out[s + "Elbow"] = Asin((elbow - shoulder).normalized().dot(tx));
    out[s + "Hand"] = Asin((hand - shoulder).normalized().dot(tx));
  }
  return out;
}

void CheckSet(const SetCase& c, const std::string& prefix)
{
  SCOPED_TRACE(std::string(c.Map) + " " + prefix + c.Names[0].second);
  auto take = MakeTake(c, prefix);
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  const bool partial = c.Rows.size() != AllRows.size();
  mocap::testing::ExpectVTKMessages expect;
  index->Update();
  vtkImageData* out = index->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 9) << expect.Text();
  EXPECT_EQ(vtkMocapTake::GetFieldString(out->GetFieldData(), "BodyMap"), c.Map);
  EXPECT_EQ(!expect.Text().empty(), partial) << expect.Text();
  auto* angle = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("Angle"));
  const auto expected = Expected(c);
  for (int r = 0; r < 9; ++r)
  {
    const std::string row = AllRows[r];
    const bool wanted = std::find(c.Rows.begin(), c.Rows.end(), row) != c.Rows.end();
    const double value = angle->GetValue(r);
    EXPECT_EQ(std::isfinite(value), wanted) << row << " = " << value;
    if (wanted)
    {
      ASSERT_TRUE(expected.count(row)) << row;
      EXPECT_NEAR(value, expected.at(row), 1e-6) << row;
    }
  }
}
} // namespace

TEST(MotionIndexMarkerSets, EveryBuiltinSetGivesItsRowsWithIndependentlyComputedAngles)
{
  for (const auto& c : Cases())
  {
    CheckSet(c, "");
  }
}

TEST(MotionIndexMarkerSets, ASubjectPrefixIsIgnored)
{
  for (const auto& c : Cases())
  {
    CheckSet(c, "IS070607:");
  }
}

TEST(MotionIndexMarkerSets, TheExpectedAnglesAreNotTrivial)
{
  // Guard the test itself: the made subject's rows differ between sides and from zero, so a
  // left/right swap or a wrong frame would be caught.
  const auto e = Expected(Cases()[0]);
  EXPECT_GT(std::abs(e.at("RightHand") - e.at("LeftHand")), 20.0);
  EXPECT_GT(std::abs(e.at("RightKnee") - e.at("LeftKnee")), 0.5);
  EXPECT_LT(e.at("Waist"), -5.0);
}

// Codamotion's unilateral acquisition (CX1 User Guide p. 60): one leg, labels without "L." or
// "R.", "the direction of travel is used to determine the side". The made subject's right leg
// (standing) or left leg (20 degrees forward) under the guide's names.
void CheckUnilateralCoda(bool right, const std::string& prefix)
{
  SCOPED_TRACE(std::string(right ? "right" : "left") + " leg " + prefix);
  SetCase c{ "codamotion",
    { { right ? RASIS : LASIS, "ASIS" }, { right ? RPSIS : LPSIS, "PSIS" },
      { SACRUM, "Sac.Wand" }, { right ? RGT : LGT, "Hip" }, { right ? RKNEL : LKNEL, "Knee" },
      { right ? RANKL : LANKL, "Ankle" }, { right ? RHEE : LHEE, "Heel" } },
    {} };
  auto take = MakeTake(c, prefix);
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  const std::string explained = index->Explain(take);
  const std::string other = right ? "LeftKnee" : "RightKnee";
  EXPECT_NE(explained.find(other + ": missing (the leg with unsided labels is on the " +
              (right ? "right" : "left") + ")"),
    std::string::npos)
    << explained;
  mocap::testing::ExpectVTKMessages expect; // the missing rows
  index->Update();
  vtkImageData* out = index->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 9) << expect.Text();
  EXPECT_EQ(vtkMocapTake::GetFieldString(out->GetFieldData(), "BodyMap"), "codamotion");
  auto* angle = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("Angle"));
  // Independently: z forward from the PSIS to the ASIS, levelled (y up), x = y x z; the hip is
  // the trochanter marker, the knee and the foot the single knee and ankle markers.
  const auto p = Subject();
  const V up(0, 1, 0);
  V z = p[right ? RASIS : LASIS] - p[right ? RPSIS : LPSIS];
  z = (z - z.dot(up) * up).normalized();
  const V x = up.cross(z);
  const V hip = p[right ? RGT : LGT];
  const std::string s = right ? "Right" : "Left";
  std::map<std::string, double> expected = {
    { s + "Knee", Asin((p[right ? RKNEL : LKNEL] - hip).normalized().dot(x)) },
    { s + "Foot", Asin((p[right ? RANKL : LANKL] - hip).normalized().dot(x)) }
  };
  for (int r = 0; r < 9; ++r)
  {
    const double value = angle->GetValue(r);
    const auto it = expected.find(AllRows[r]);
    EXPECT_EQ(std::isfinite(value), it != expected.end()) << AllRows[r] << " = " << value;
    if (it != expected.end())
    {
      EXPECT_NEAR(value, it->second, 1e-6) << AllRows[r];
    }
  }
}

TEST(MotionIndexMarkerSets, CodamotionUnilateralLegGivesItsSidesRows)
{
  for (bool right : { true, false })
  {
    CheckUnilateralCoda(right, "");
    CheckUnilateralCoda(right, "IS070607:");
  }
}

TEST(MotionIndexMarkerSets, NoComputableRowIsAnError)
{
  auto take = vtkSmartPointer<vtkPolyData>::New();
  vtkMocapTake::Initialize(take, 1, 2, false);
  vtkMocapTake::SetJoint(take, 0, "RFT1", -1);
  vtkMocapTake::SetJoint(take, 1, "PV1", -1);
  vtkMocapTake::SetFrameRate(take, 50);
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  mocap::testing::ExpectVTKMessages expect;
  index->Update();
  EXPECT_EQ(index->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_NE(expect.Text().find("no body map matches"), std::string::npos) << expect.Text();
}

#ifdef MOCAP_HAVE_C3D_READER
TEST(MotionIndexMarkerSets, ViconC3DOneArmWithUnsidedLabelsGivesItsArmRows)
{
  // ezc3d's Vicon.c3d: subject "Daphnee", a shoulder study of one arm whose labels carry no
  // side (ACRO_tip, EPICl/EPICm, STYLr/STYLu), pelvis ASISr/ASISl/PSISr/PSISl, thorax STER,
  // XIPH, T10. The arm is put on the side its acromion marker lies in the pelvis frame.
  MOCAP_CORPUS_FILE_OR_SKIP(path, "ezc3d-testFiles/Vicon.c3d");
  mocap::testing::ReadTake<vtkMocapC3DReader> c3d(path);
  ASSERT_TRUE(c3d.Take);
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(c3d.Take);
  const std::string explained = index->Explain(c3d.Take);
  EXPECT_NE(explained.find("RightElbow: mid-point of Daphnee:EPICl and Daphnee:EPICm (an arm "
                           "with unsided labels"),
    std::string::npos)
    << explained;
  EXPECT_NE(explained.find("LeftElbow: missing (the arm with unsided labels is on the right)"),
    std::string::npos)
    << explained;
  mocap::testing::ExpectVTKMessages expect; // the missing rows, named once
  index->Update();
  vtkImageData* out = index->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  ASSERT_EQ(dims[1], 9);
  auto* names = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("RowNames"));
  auto* angle = vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("Angle"));
  ASSERT_TRUE(names && angle);
  mocap::TakeView view;
  std::string error;
  ASSERT_TRUE(view.Bind(c3d.Take, error)) << error;
  auto marker = [&](const char* n, vtkIdType f) {
    return Eigen::Vector3d(view.Position(f, view.JointIndex(std::string("Daphnee:") + n)));
  };
  int checked = 0;
  for (int r = 0; r < 9; ++r)
  {
    const std::string row = names->GetValue(r);
    const bool wanted = row == "RightElbow" || row == "RightHand" || row == "Waist";
    int finite = 0;
    for (int f = 0; f < dims[0]; ++f)
    {
      finite += std::isfinite(angle->GetValue(r * dims[0] + f)) ? 1 : 0;
    }
    if (!wanted)
    {
      EXPECT_EQ(finite, 0) << row;
      continue;
    }
    EXPECT_GT(finite, dims[0] * 9 / 10) << row;
    if (row == "Waist")
    {
      continue;
    }
    // The row at three frames, computed here from the markers: the thorax y up the sternum
    // (XIPH -> STER), z from T10 forward, x = y cross z; the shoulder 50 mm below ACRO_tip;
    // the elbow and wrist the mid-points of the epicondyles and styloids.
    for (vtkIdType f : { 50, 250, 450 })
    {
      const Eigen::Vector3d ster = marker("STER", f), xiph = marker("XIPH", f);
      const Eigen::Vector3d t10 = marker("T10", f);
      const Eigen::Vector3d y = (ster - xiph).normalized();
      Eigen::Vector3d z = 0.5 * (ster + xiph) - t10;
      z = (z - z.dot(y) * y).normalized();
      const Eigen::Vector3d x = y.cross(z);
      const Eigen::Vector3d shoulder = marker("ACRO_tip", f) - 50.0 * y;
      const Eigen::Vector3d point = row == "RightElbow"
        ? Eigen::Vector3d(0.5 * (marker("EPICl", f) + marker("EPICm", f)))
        : Eigen::Vector3d(0.5 * (marker("STYLr", f) + marker("STYLu", f)));
      if (!(point - shoulder).allFinite() || !x.allFinite())
      {
        continue;
      }
      const double expected = std::asin((point - shoulder).normalized().dot(x)) * 180.0 / M_PI;
      EXPECT_NEAR(angle->GetValue(r * dims[0] + f), expected, 1e-6) << row << " frame " << f;
      ++checked;
    }
  }
  EXPECT_GE(checked, 4);
}
#endif
