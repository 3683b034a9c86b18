// The gap-fill accuracy benchmark (Documentation/Interpolation.md has the table and the
// command): on real takes, hide gaps of 5, 10, 20, 40 and 80 frames at seeded random places
// where the data is measured, fill them with every method, and report per take, gap length and
// method the position RMSE against the hidden truth (mm), the worst segment-length error after
// restoration (relative, for takes with a hierarchy), the orientation error of the filled
// joints (degrees, for takes with orientations), the joint-angle error (degrees: the angles of
// vtkMocapJointAngles on the filled take against those of the original, over the frames and
// angles that the hidden samples affect), and an oracle: the error if the best single method
// had been chosen for each gap by its true error (a floor for any per-gap choice).
//
//   BenchGapFillAccuracy [--gaps N] [--seed S] [--methods a,b,...] FILE[:MM_PER_UNIT] ...
//
// --methods keeps only the variants named (their names as in the table, e.g. "spline,pca,auto";
// the spline, the reference of the ratios, is always run).
//
// Gaps are hidden in batches that share no frame, so each gap's neighbours are measured, and
// each gap has two measured frames of context on both sides (the paper's Bezier needs them).
#include "MocapGapFill.h"
#include "MocapTakeIO.h"
#include "MocapTakeView.h"
#include "vtkMocapJointAngles.h"
#include "vtkMocapTake.h"

#include "vtkAbstractArray.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace
{
using mocap::interp::AlphaMode;
using mocap::interp::Method;

struct Variant
{
  const char* Name;
  Method FillMethod;
  AlphaMode Alpha;
  double AlphaValue;
};

const Variant Variants[] = {
  { "bezier a=5", Method::Bezier, AlphaMode::Given, 5.0 },
  { "bezier a=10", Method::Bezier, AlphaMode::Given, 10.0 },
  { "bezier a=auto", Method::Bezier, AlphaMode::Auto, 0.0 },
  { "bezier a=fit", Method::Bezier, AlphaMode::Fit, 0.0 },
  { "linear", Method::Linear, AlphaMode::Auto, 0.0 },
  { "spline", Method::CubicSpline, AlphaMode::Auto, 0.0 },
  { "pchip", Method::Pchip, AlphaMode::Auto, 0.0 },
  { "rigid", Method::Rigid, AlphaMode::Auto, 0.0 },
  { "pca", Method::Pca, AlphaMode::Auto, 0.0 },
  { "auto", Method::Auto, AlphaMode::Auto, 0.0 },
};
constexpr int VariantCount = sizeof(Variants) / sizeof(Variants[0]);
const int Lengths[] = { 5, 10, 20, 40, 80 };

struct Gap
{
  int Joint;
  long long First, Last;
};

struct Score
{
  double SquaredError = 0.0;
  long long Samples = 0;
  double WorstLength = 0.0;
  double AngleSum = 0.0;
  long long Angles = 0;
  double JointAngleSquares = 0.0;
  long long JointAngles = 0;
  std::vector<double> GapSquares; ///< per hidden gap, in batch order
};

// The joint angles (F x columns, degrees, NaN where undefined) of `take`, or empty when the
// filter cannot find its segments.
std::vector<double> JointAnglesOf(vtkPolyData* take)
{
  vtkNew<vtkMocapJointAngles> angles;
  angles->SetInputData(take);
  angles->SetGlobalWarningDisplay(0);
  angles->Update();
  vtkTable* t = angles->GetOutput();
  std::vector<double> out;
  const vtkIdType rows = t->GetNumberOfRows();
  const vtkIdType cols = t->GetNumberOfColumns() - 2;
  if (rows == 0 || cols <= 0)
  {
    return out;
  }
  out.resize(static_cast<std::size_t>(rows * cols));
  for (vtkIdType c = 0; c < cols; ++c)
  {
    vtkDataArray* a = vtkDataArray::SafeDownCast(t->GetColumn(c + 2));
    for (vtkIdType r = 0; r < rows; ++r)
    {
      out[static_cast<std::size_t>(r * cols + c)] = a ? a->GetTuple1(r) : std::nan("");
    }
  }
  return out;
}

// The difference of two angles in degrees, wrapped to [-180, 180].
double AngleDifference(double a, double b)
{
  double d = std::fmod(a - b, 360.0);
  d = d > 180.0 ? d - 360.0 : (d < -180.0 ? d + 360.0 : d);
  return d;
}
} // namespace

int main(int argc, char** argv)
{
  int gapsPerLength = 60;
  unsigned seed = 2026;
  std::vector<std::pair<std::string, double>> files;
  std::string only;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "--gaps" && i + 1 < argc)
    {
      gapsPerLength = std::max(1, std::atoi(argv[++i]));
    }
    else if (a == "--methods" && i + 1 < argc)
    {
      only = argv[++i];
      only = only.empty() ? only : "," + only + ",";
    }
    else if (a == "--seed" && i + 1 < argc)
    {
      seed = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
    }
    else
    {
      // FILE or FILE:MM_PER_UNIT (BVH records no unit).
      const auto colon = a.rfind(':');
      double scale = 0.0;
      std::string path = a;
      if (colon != std::string::npos && colon + 1 < a.size() &&
          std::isdigit(static_cast<unsigned char>(a[colon + 1])))
      {
        scale = std::atof(a.c_str() + colon + 1);
        path = a.substr(0, colon);
      }
      files.emplace_back(path, scale);
    }
  }
  if (files.empty())
  {
    std::cerr << "usage: BenchGapFillAccuracy [--gaps N] [--seed S] [--methods a,b] "
                 "FILE[:MM_PER_UNIT]...\n";
    return 2;
  }
  std::printf("| take | gap | method | RMSE mm | / spline | worst length error | "
              "orientation error deg | joint-angle RMSE deg (entries) |\n"
              "|---|---|---|---|---|---|---|---|\n");
  int failures = 0;
  std::string summary; // the targets' table, printed at the end
  for (const auto& file : files)
  {
    mocap::app::LoadedTake loaded;
    std::string error;
    mocap::app::ReadOptions options;
    if (!mocap::app::ReadTake(file.first, options, loaded, error))
    {
      std::cerr << error << "\n";
      return 1;
    }
    vtkPolyData* take = loaded.Take;
    double mmPerUnit = file.second;
    if (mmPerUnit <= 0.0)
    {
      mmPerUnit = vtkMocapTake::MillimetresPerUnit(vtkMocapTake::GetUnits(take));
    }
    if (mmPerUnit <= 0.0)
    {
      std::cerr << file.first << ": unknown length unit; give FILE:MM_PER_UNIT\n";
      return 1;
    }
    mocap::TakeView view;
    if (!view.Bind(take, error))
    {
      std::cerr << file.first << ": " << error << "\n";
      return 1;
    }
    const long long F = view.Frames();
    const int J = view.Joints();
    const std::vector<std::uint8_t> valid(view.Valid(), view.Valid() + view.Samples());
    const std::vector<double> positions(view.Positions().data(),
                                        view.Positions().data() + 3 * view.Samples());
    std::vector<double> orientations;
    if (view.HasOrientation())
    {
      orientations.assign(view.OrientationWXYZ(), view.OrientationWXYZ() + 4 * view.Samples());
    }
    bool hierarchy = false;
    for (int p : view.Parents())
    {
      hierarchy = hierarchy || p >= 0;
    }
    // Segment lengths as the filler measures them (median over measured frames).
    std::vector<double> lengths(J, -1.0);
    for (int c = 0; c < J && hierarchy; ++c)
    {
      const int p = view.Parents()[c];
      if (p < 0)
      {
        continue;
      }
      std::vector<double> d;
      for (long long f = 0; f < F; ++f)
      {
        if (valid[f * J + c] == 1 && valid[f * J + p] == 1)
        {
          d.push_back((view.Position(f, c) - view.Position(f, p)).norm());
        }
      }
      if (!d.empty())
      {
        std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
        lengths[c] = d[d.size() / 2];
      }
    }
    const std::string name = file.first.substr(file.first.find_last_of('/') + 1);
    // The joint angles of the original take, and a copy of it that receives each fill.
    vtkNew<vtkPolyData> work;
    work->DeepCopy(take);
    mocap::TakeView workView;
    if (!workView.Bind(work, error))
    {
      std::cerr << file.first << ": " << error << "\n";
      return 1;
    }
    const std::vector<double> trueAngles = JointAnglesOf(take);
    const long long angleColumns =
      trueAngles.empty() ? 0 : static_cast<long long>(trueAngles.size()) / F;
    auto anglesOf = [&](const std::vector<double>& p, const std::vector<double>& q,
                        const std::vector<std::uint8_t>& ok)
    {
      std::copy(p.begin(), p.end(), workView.Positions().data());
      if (!q.empty())
      {
        std::copy(q.begin(), q.end(), workView.OrientationWXYZ());
      }
      std::copy(ok.begin(), ok.end(), workView.Valid());
      work->GetPoints()->Modified();
      for (int a = 0; a < work->GetPointData()->GetNumberOfArrays(); ++a)
      {
        work->GetPointData()->GetAbstractArray(a)->Modified();
      }
      work->Modified();
      return JointAnglesOf(work);
    };
    for (int L : Lengths)
    {
      if (F < 3 * L + 10)
      {
        continue;
      }
      // Batches of gaps that share no frame; each gap's joint measured from First-2 to Last+2.
      std::mt19937_64 rng(seed * 131ULL + static_cast<unsigned long long>(L));
      std::uniform_int_distribution<long long> pickFrame(2, F - L - 3);
      std::uniform_int_distribution<int> pickJoint(0, J - 1);
      std::vector<std::vector<Gap>> batches;
      int total = 0;
      std::vector<Gap> batch;
      std::vector<char> busy(F, 0);
      for (int attempt = 0; attempt < 200 * gapsPerLength && total < gapsPerLength; ++attempt)
      {
        const int j = pickJoint(rng);
        const long long a = pickFrame(rng), b = a + L - 1;
        bool ok = true;
        for (long long f = a - 2; f <= b + 2 && ok; ++f)
        {
          ok = valid[f * J + j] == 1 && !busy[f];
        }
        if (!ok)
        {
          if (attempt % 50 == 49 && !batch.empty())
          {
            batches.push_back(batch); // the take is full: start a new batch
            batch.clear();
            std::fill(busy.begin(), busy.end(), 0);
          }
          continue;
        }
        for (long long f = std::max<long long>(0, a - 4); f <= std::min(F - 1, b + 4); ++f)
        {
          busy[f] = 1;
        }
        batch.push_back({ j, a, b });
        ++total;
      }
      if (!batch.empty())
      {
        batches.push_back(batch);
      }
      if (total == 0)
      {
        continue;
      }
      Score scores[VariantCount];
      // Per batch, the (frame, angle) entries the hidden samples affect: those that change when
      // the hidden samples are moved by 100 mm and turned by 30 degrees.
      std::vector<std::vector<long long>> affected(batches.size());
      for (std::size_t b = 0; b < batches.size() && angleColumns > 0; ++b)
      {
        std::vector<double> p = positions;
        std::vector<double> q = orientations;
        const Eigen::Quaterniond turn(
          Eigen::AngleAxisd(0.5236, Eigen::Vector3d(1, 2, 3).normalized()));
        for (const auto& g : batches[b])
        {
          for (long long f = g.First; f <= g.Last; ++f)
          {
            const long long i = f * J + g.Joint;
            for (int d = 0; d < 3; ++d)
            {
              p[3 * i + d] += 100.0 / mmPerUnit;
            }
            if (!q.empty())
            {
              mocap::QuaternionToWXYZ(turn * mocap::QuaternionFromWXYZ(q.data() + 4 * i),
                                      q.data() + 4 * i);
            }
          }
        }
        const std::vector<double> moved = anglesOf(p, q, valid);
        for (const auto& g : batches[b])
        {
          for (long long f = g.First; f <= g.Last; ++f)
          {
            for (long long c = 0; c < angleColumns; ++c)
            {
              const long long i = f * angleColumns + c;
              const double a = trueAngles[i], m = moved[i];
              if (std::isfinite(a) && (!std::isfinite(m) || std::abs(AngleDifference(m, a)) > 1e-6))
              {
                affected[b].push_back(i);
              }
            }
          }
        }
        std::sort(affected[b].begin(), affected[b].end());
        affected[b].erase(std::unique(affected[b].begin(), affected[b].end()), affected[b].end());
      }
      // The floor of the paper's form: per gap, the two alphas (one per end) that minimise the
      // error against the hidden truth. The Bezier is linear in them, b = base + a0 g0 + a3 g3,
      // so they solve a 2 x 2 least-squares problem.
      double alphaFloorSquares = 0.0;
      long long alphaFloorSamples = 0;
      for (const auto& gaps : batches)
      {
        for (const auto& g : gaps)
        {
          auto x = [&](long long f)
          {
            return Eigen::Vector3d(positions.data() + 3 * (f * J + g.Joint));
          };
          const long long s0 = g.First - 1, e0 = g.Last + 1;
          const Eigen::Vector3d p0 = x(s0), p3 = x(e0), d0 = p0 - x(s0 - 1), d3 = p3 - x(e0 + 1);
          Eigen::Matrix2d n = Eigen::Matrix2d::Zero();
          Eigen::Vector2d r = Eigen::Vector2d::Zero();
          std::vector<Eigen::Vector3d> base, g0, g3;
          for (long long k = g.First; k <= g.Last; ++k)
          {
            const double t = static_cast<double>(k - s0) / static_cast<double>(e0 - s0), u = 1 - t;
            base.push_back((u * u * u + 3 * u * u * t) * p0 + (3 * u * t * t + t * t * t) * p3);
            g0.push_back(3 * u * u * t * d0);
            g3.push_back(3 * u * t * t * d3);
            const Eigen::Vector3d res = x(k) - base.back();
            n(0, 0) += g0.back().squaredNorm();
            n(0, 1) += g0.back().dot(g3.back());
            n(1, 1) += g3.back().squaredNorm();
            r(0) += g0.back().dot(res);
            r(1) += g3.back().dot(res);
          }
          n(1, 0) = n(0, 1);
          const Eigen::Vector2d a = n.completeOrthogonalDecomposition().solve(r);
          for (std::size_t i = 0; i < base.size(); ++i)
          {
            const Eigen::Vector3d err =
              base[i] + a(0) * g0[i] + a(1) * g3[i] - x(g.First + static_cast<long long>(i));
            alphaFloorSquares += err.squaredNorm() * mmPerUnit * mmPerUnit;
            ++alphaFloorSamples;
          }
        }
      }
      const double alphaFloorRmse =
        std::sqrt(alphaFloorSquares / static_cast<double>(std::max<long long>(1, alphaFloorSamples)));
      auto wanted = [&](int v)
      {
        return only.empty() || v == 5 ||
          only.find("," + std::string(Variants[v].Name) + ",") != std::string::npos;
      };
      for (int v = 0; v < VariantCount; ++v)
      {
        if (!wanted(v))
        {
          continue;
        }
        for (std::size_t b = 0; b < batches.size(); ++b)
        {
          const auto& gaps = batches[b];
          std::vector<double> p = positions;
          std::vector<double> q = orientations;
          std::vector<std::uint8_t> ok = valid;
          for (const auto& g : gaps)
          {
            for (long long f = g.First; f <= g.Last; ++f)
            {
              ok[f * J + g.Joint] = 0;
            }
          }
          mocap::interp::TakeArrays arrays;
          arrays.Frames = F;
          arrays.Joints = J;
          arrays.Positions = p.data();
          arrays.Orientations = q.empty() ? nullptr : q.data();
          arrays.Valid = ok.data();
          arrays.Parents = view.Parents();
          mocap::interp::Settings s;
          s.FillMethod = Variants[v].FillMethod;
          s.Alpha = Variants[v].Alpha;
          s.AlphaValue = Variants[v].AlphaValue;
          s.Seed = seed;
          mocap::interp::Result r;
          if (!mocap::interp::FillGaps(arrays, s, r, error))
          {
            std::cerr << name << ": " << error << "\n";
            return 1;
          }
          Score& sc = scores[v];
          if (!affected[b].empty())
          {
            const std::vector<double> filled = anglesOf(p, q, ok);
            for (long long i : affected[b])
            {
              const double d = std::isfinite(filled[i]) ? AngleDifference(filled[i], trueAngles[i])
                                                        : 180.0; // lost: counted as the worst
              sc.JointAngleSquares += d * d;
              ++sc.JointAngles;
            }
          }
          for (const auto& g : gaps)
          {
            double gapSquares = 0.0;
            for (long long f = g.First; f <= g.Last; ++f)
            {
              const long long i = f * J + g.Joint;
              if (ok[i] != 2)
              {
                ++failures;
                std::cerr << name << ": " << Variants[v].Name << " left a hidden sample\n";
                continue;
              }
              for (int d = 0; d < 3; ++d)
              {
                const double e = (p[3 * i + d] - positions[3 * i + d]) * mmPerUnit;
                sc.SquaredError += e * e;
                gapSquares += e * e;
              }
              ++sc.Samples;
              const int par = view.Parents()[g.Joint];
              if (hierarchy && par >= 0 && lengths[g.Joint] > 0.0)
              {
                const long long ip = f * J + par;
                const double l = std::sqrt(std::pow(p[3 * i] - p[3 * ip], 2) +
                                           std::pow(p[3 * i + 1] - p[3 * ip + 1], 2) +
                                           std::pow(p[3 * i + 2] - p[3 * ip + 2], 2));
                sc.WorstLength =
                  std::max(sc.WorstLength, std::abs(l - lengths[g.Joint]) / lengths[g.Joint]);
              }
              if (!q.empty())
              {
                const Eigen::Quaterniond a = mocap::QuaternionFromWXYZ(q.data() + 4 * i);
                const Eigen::Quaterniond b = mocap::QuaternionFromWXYZ(orientations.data() + 4 * i);
                sc.AngleSum += a.angularDistance(b) * 180.0 / 3.14159265358979323846;
                ++sc.Angles;
              }
            }
            sc.GapSquares.push_back(gapSquares);
          }
        }
      }
      const double splineRmse =
        std::sqrt(scores[5].SquaredError / std::max<long long>(1, scores[5].Samples));
      for (int v = 0; v < VariantCount; ++v)
      {
        if (!wanted(v))
        {
          continue;
        }
        const Score& sc = scores[v];
        const double rmse = std::sqrt(sc.SquaredError / std::max<long long>(1, sc.Samples));
        char length[32] = "-", angle[32] = "-", jointAngle[48] = "-";
        if (sc.JointAngles)
        {
          std::snprintf(jointAngle, sizeof jointAngle, "%.2f (%lld)",
                        std::sqrt(sc.JointAngleSquares / static_cast<double>(sc.JointAngles)),
                        sc.JointAngles);
        }
        if (hierarchy)
        {
          std::snprintf(length, sizeof length, "%.1e", sc.WorstLength);
        }
        if (sc.Angles)
        {
          std::snprintf(angle, sizeof angle, "%.2f", sc.AngleSum / sc.Angles);
        }
        std::printf("| %s | %d (%d gaps) | %s | %.4g | %.3g | %s | %s | %s |\n", name.c_str(), L,
                    total, Variants[v].Name, rmse, rmse / splineRmse, length, angle, jointAngle);
      }
      // The targets: Bezier alpha = auto within 5 % of the spline; Auto at most 1.1x
      // the spline at 5-10 frames and 0.35x at 40-80; Auto at most 1.1x the best single method.
      auto rmseOf = [&](int v)
      {
        return std::sqrt(scores[v].SquaredError / std::max<long long>(1, scores[v].Samples));
      };
      int best = -1;
      for (int v = 0; v < VariantCount - 1; ++v)
      {
        if (wanted(v) && scores[v].Samples > 0 && (best < 0 || rmseOf(v) < rmseOf(best)))
        {
          best = v;
        }
      }
      const int autoV = VariantCount - 1, bezierAuto = 2;
      // The oracle: per gap the single method (every variant but Auto) with the least error.
      double oracleSquares = 0.0;
      for (std::size_t g = 0; g < scores[5].GapSquares.size(); ++g)
      {
        double least = scores[5].GapSquares[g];
        for (int v = 0; v < autoV; ++v)
        {
          if (wanted(v) && scores[v].GapSquares.size() == scores[5].GapSquares.size())
          {
            least = std::min(least, scores[v].GapSquares[g]);
          }
        }
        oracleSquares += least;
      }
      const double oracleRmse =
        std::sqrt(oracleSquares / static_cast<double>(std::max<long long>(1, scores[5].Samples)));
      auto angleRmseOf = [&](int v)
      {
        char text[32] = "-";
        if (wanted(v) && scores[v].JointAngles)
        {
          std::snprintf(
            text, sizeof text, "%.2f",
            std::sqrt(scores[v].JointAngleSquares / static_cast<double>(scores[v].JointAngles)));
        }
        return std::string(text);
      };
      auto ratio = [&](bool ok, double num, double den)
      {
        char text[32] = "-";
        if (ok)
        {
          std::snprintf(text, sizeof text, "%.3g", num / den);
        }
        return std::string(text);
      };
      char line[512];
      std::snprintf(
        line, sizeof line, "| %s | %d | %s | %.3g | %s | %s (%s) | %.3g | %s | %s, %s |\n",
        name.c_str(), L, ratio(wanted(bezierAuto), rmseOf(bezierAuto), splineRmse).c_str(),
        alphaFloorRmse / splineRmse,
        ratio(wanted(autoV), rmseOf(autoV), splineRmse).c_str(),
        ratio(wanted(autoV) && best >= 0, rmseOf(autoV), best >= 0 ? rmseOf(best) : 1.0).c_str(),
        best >= 0 ? Variants[best].Name : "-", oracleRmse / splineRmse,
        ratio(wanted(autoV), rmseOf(autoV), oracleRmse).c_str(), angleRmseOf(5).c_str(),
        angleRmseOf(autoV).c_str());
      summary += line;
      std::fflush(stdout);
    }
  }
  std::printf("\n| take | gap | bezier a=auto / spline | bezier floor / spline | auto / spline | "
              "auto / best single (best single) | oracle / spline | auto / oracle | joint-angle "
              "RMSE deg (spline, auto) |\n|---|---|---|---|---|---|---|---|---|\n%s",
              summary.c_str());
  return failures ? 1 : 0;
}
