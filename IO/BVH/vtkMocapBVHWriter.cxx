#include "vtkMocapBVHWriter.h"

#include "MocapAtomicFile.h"
#include "MocapBVHEncoder.h"
#include "MocapBVHParser.h"
#include "MocapQuaternion.h"
#include "MocapTakeArrays.h"
#include "MocapTakeView.h"
#include "vtkMocapTake.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkMocapBVHWriter);

vtkMocapBVHWriter::vtkMocapBVHWriter() = default;

void vtkMocapBVHWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->FileName << "\n";
  os << indent << "Precision: " << this->Precision << "\n";
  os << indent << "AllJointsWithPositions: " << this->AllJointsWithPositions << "\n";
}

int vtkMocapBVHWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

namespace
{
using mocap::bvh::Channel;

bool ParseChannels(const std::string& text, std::vector<Channel>& channels)
{
  static const char* names[] = { "Xposition", "Yposition", "Zposition",
                                 "Xrotation", "Yrotation", "Zrotation" };
  std::istringstream ss(text);
  std::string word;
  channels.clear();
  while (ss >> word)
  {
    bool found = false;
    for (int c = 0; c < 6; ++c)
    {
      if (word == names[c])
      {
        channels.push_back(static_cast<Channel>(c));
        found = true;
      }
    }
    if (!found)
    {
      return false;
    }
  }
  return true;
}

// A BVH name is one token.
std::string TokenName(const std::string& name, int j)
{
  std::string s = name.empty() ? "Joint" + std::to_string(j + 1) : name;
  for (char& c : s)
  {
    if (std::isspace(static_cast<unsigned char>(c)) || c == '{' || c == '}')
    {
      c = '_';
    }
  }
  return s;
}

// The rotation that takes `up` ("X", "-Y", "Z"...) onto +Y.
Eigen::Quaterniond ToYUp(const std::string& upAxis)
{
  std::string axis = upAxis;
  double sign = 1.0;
  if (!axis.empty() && (axis[0] == '+' || axis[0] == '-'))
  {
    sign = axis[0] == '-' ? -1.0 : 1.0;
    axis = axis.substr(1);
  }
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  if (axis == "X" || axis == "x")
  {
    up = Eigen::Vector3d::UnitX();
  }
  else if (axis == "Z" || axis == "z")
  {
    up = Eigen::Vector3d::UnitZ();
  }
  up *= sign;
  if (up.dot(Eigen::Vector3d::UnitY()) < -0.5)
  {
    return Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  }
  return Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d::UnitY());
}

std::string FrameTimeText(double rate)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.10g", 1.0 / rate);
  return buffer;
}
} // namespace

void vtkMocapBVHWriter::WriteData()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  const std::string target = this->FileName;
  auto fail = [&](unsigned long code, const std::string& message)
  {
    vtkErrorMacro(<< (target.empty() ? std::string("BVH writer") : target) << ": " << message);
    this->SetErrorCode(code);
  };
  if (target.empty())
  {
    fail(vtkErrorCode::NoFileNameError, "no FileName set");
    return;
  }
  vtkPolyData* take = vtkPolyData::SafeDownCast(this->GetInput());
  mocap::TakeView view;
  std::string error;
  if (!take || !view.Bind(take, error))
  {
    fail(vtkErrorCode::UnknownError, "the input is not a take (" + (take ? error : "none") + ")");
    return;
  }
  if (!view.HasOrientation())
  {
    fail(vtkErrorCode::UnknownError,
         "the take has no orientations (a marker-only take): BVH stores joint rotations, which "
         "cannot be made from independent markers; write it as .c3d, .trc, .h5 or .csv");
    return;
  }
  const int J = view.Joints();
  const vtkIdType F = view.Frames();
  vtkFieldData* fd = take->GetFieldData();

  // The layout: the take's own BVH one when it is complete, else the default.
  mocap::bvh::Document doc;
  doc.Joints.resize(J);
  auto* channelsArray = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BVH:Channels"));
  auto* offsetsArray = vtkDataArray::SafeDownCast(fd->GetAbstractArray("BVH:Offsets"));
  auto* endArray = vtkDataArray::SafeDownCast(fd->GetAbstractArray("BVH:EndSite"));
  bool own = channelsArray && offsetsArray && channelsArray->GetNumberOfValues() == J &&
    offsetsArray->GetNumberOfTuples() == J && offsetsArray->GetNumberOfComponents() == 3;
  double unitScale = 1.0;
  if (own)
  {
    const double from =
      vtkMocapTake::MillimetresPerUnit(vtkMocapTake::GetFieldString(fd, "BVH:FileUnits"));
    const double to = vtkMocapTake::MillimetresPerUnit(vtkMocapTake::GetUnits(take));
    if (from > 0 && to > 0)
    {
      unitScale = from / to;
    }
  }
  for (int j = 0; j < J && own; ++j)
  {
    mocap::bvh::Joint& joint = doc.Joints[j];
    joint.Name = TokenName(view.JointNames()[j], j);
    joint.Parent = view.Parents()[j];
    joint.EndSite = endArray && endArray->GetNumberOfTuples() == J && endArray->GetTuple1(j) != 0;
    if (!ParseChannels(channelsArray->GetValue(j), joint.Channels) ||
        (joint.EndSite && !joint.Channels.empty()))
    {
      own = false;
      break;
    }
    for (int k = 0; k < 3; ++k)
    {
      joint.Offset[k] = offsetsArray->GetComponent(j, k) * unitScale;
    }
  }
  // An End Site must be a leaf under a joint.
  for (int j = 0; j < J && own; ++j)
  {
    if (doc.Joints[j].EndSite && doc.Joints[j].Parent < 0)
    {
      own = false;
    }
    const int p = doc.Joints[j].Parent;
    if (p >= 0 && doc.Joints[p].EndSite)
    {
      own = false;
    }
  }

  // Poses, turned to Y up when the take's up axis is another.
  const Eigen::Quaterniond toY = ToYUp(vtkMocapTake::GetUpAxis(take));
  const bool turn = toY.vec().norm() > 1e-12;
  std::vector<double> positions(static_cast<std::size_t>(3 * view.Samples()));
  std::vector<double> orientations(static_cast<std::size_t>(4 * view.Samples()));
  for (vtkIdType i = 0; i < view.Samples(); ++i)
  {
    const vtkIdType f = i / J;
    const int j = static_cast<int>(i % J);
    Eigen::Vector3d p = view.Position(f, j);
    Eigen::Quaterniond q = view.Orientation(f, j);
    if (turn)
    {
      p = toY * p;
      q = toY * q;
    }
    Eigen::Map<Eigen::Vector3d>(positions.data() + 3 * i) = p;
    mocap::QuaternionToWXYZ(q, orientations.data() + 4 * i);
  }

  if (!own)
  {
    const bool hadLayout = channelsArray || offsetsArray;
    if (hadLayout)
    {
      vtkWarningMacro(<< target << ": the take's BVH layout does not match its " << J
                      << " joints; writing the default layout");
    }
    for (int j = 0; j < J; ++j)
    {
      mocap::bvh::Joint& joint = doc.Joints[j];
      joint = mocap::bvh::Joint();
      joint.Name = TokenName(view.JointNames()[j], j);
      joint.Parent = view.Parents()[j];
      if (joint.Parent < 0 || this->AllJointsWithPositions)
      {
        joint.Channels = { Channel::Xposition, Channel::Yposition, Channel::Zposition };
      }
      joint.Channels.insert(joint.Channels.end(),
                            { Channel::Zrotation, Channel::Xrotation, Channel::Yrotation });
      const int p = joint.Parent;
      for (vtkIdType f = 0; p >= 0 && f < F; ++f)
      {
        if (view.Valid(f, j) != mocap::Missing && view.Valid(f, p) != mocap::Missing)
        {
          const std::size_t sj = 3 * (f * J + j), sp = 3 * (f * J + p);
          const Eigen::Quaterniond qp =
            mocap::QuaternionFromWXYZ(orientations.data() + 4 * (f * J + p));
          const Eigen::Vector3d local = qp.conjugate() *
            (Eigen::Vector3d(positions.data() + sj) - Eigen::Vector3d(positions.data() + sp));
          if (local.allFinite())
          {
            for (int k = 0; k < 3; ++k)
            {
              joint.Offset[k] = local[k];
            }
            break;
          }
        }
      }
    }
  }
  // Channel columns in the order the hierarchy is written (depth first from each root).
  {
    std::vector<std::vector<int>> kids(J);
    for (int j = 0; j < J; ++j)
    {
      if (doc.Joints[j].Parent >= 0)
      {
        kids[doc.Joints[j].Parent].push_back(j);
      }
    }
    int column = 0;
    std::vector<int> stack;
    for (int r = J - 1; r >= 0; --r)
    {
      if (doc.Joints[r].Parent < 0)
      {
        stack.push_back(r);
      }
    }
    while (!stack.empty())
    {
      const int j = stack.back();
      stack.pop_back();
      doc.Joints[j].FirstChannel = column;
      column += static_cast<int>(doc.Joints[j].Channels.size());
      for (auto k = kids[j].rbegin(); k != kids[j].rend(); ++k)
      {
        stack.push_back(*k);
      }
    }
    doc.ChannelCount = column;
  }
  this->UpdateProgress(0.1);

  // The original rows, as hints, when the layout is the take's own and they are its frames.
  std::vector<double> hints;
  auto* motionArray = vtkDataArray::SafeDownCast(fd->GetAbstractArray("BVH:Motion"));
  if (own && !turn && motionArray && motionArray->GetNumberOfTuples() == F &&
      motionArray->GetNumberOfComponents() == doc.ChannelCount)
  {
    hints.resize(static_cast<std::size_t>(F) * doc.ChannelCount);
    for (vtkIdType f = 0; f < F; ++f)
    {
      for (int c = 0; c < doc.ChannelCount; ++c)
      {
        hints[f * doc.ChannelCount + c] = motionArray->GetComponent(f, c);
      }
    }
    // Position hints are in the file's units.
    for (const auto& joint : doc.Joints)
    {
      for (std::size_t c = 0; c < joint.Channels.size() && unitScale != 1.0; ++c)
      {
        if (!mocap::bvh::IsRotation(joint.Channels[c]))
        {
          for (vtkIdType f = 0; f < F; ++f)
          {
            hints[f * doc.ChannelCount + joint.FirstChannel + c] *= unitScale;
          }
        }
      }
    }
  }
  std::vector<double> motion(static_cast<std::size_t>(F) * doc.ChannelCount);
  mocap::bvh::EncodeInput input;
  input.Positions = positions.data();
  input.Orientations = orientations.data();
  input.Valid = view.Valid();
  input.Frames = static_cast<std::size_t>(F);
  input.Hints = hints.empty() ? nullptr : hints.data();
  mocap::bvh::EncodeReport report;
  if (!mocap::bvh::EncodeMotion(doc, input, motion.data(), report, error))
  {
    fail(vtkErrorCode::UnknownError, error);
    return;
  }
  if (report.HeldSamples > 0)
  {
    vtkWarningMacro(<< target << ": " << report.HeldSamples
                    << " missing joint samples written as the frame before (BVH has no gaps)");
  }
  if (report.LargestResidual > 1e-3)
  {
    vtkWarningMacro(<< target << ": joints with fewer than three rotation channels cannot "
                    << "express the take's rotations exactly (up to "
                    << report.LargestResidual * 180.0 / M_PI << " degrees lost)");
  }
  this->UpdateProgress(0.6);

  // Frame Time: as written while the rate is the one read from it.
  std::string frameTime = vtkMocapTake::GetFieldString(fd, "BVH:FrameTime");
  if (!frameTime.empty())
  {
    mocap::bvh::Document probe;
    probe.FrameTimeText = frameTime;
    probe.FrameTime = std::atof(frameTime.c_str());
    if (!(probe.FrameTime > 0) ||
        std::fabs(probe.FrameRate() - view.FrameRate()) > 1e-9 * view.FrameRate())
    {
      frameTime.clear();
    }
  }
  if (frameTime.empty())
  {
    frameTime = FrameTimeText(view.FrameRate());
  }

  const int decimals = this->Precision;
  const bool written = mocap::WriteAtomically(
    target,
    [&](const std::string& temporary, std::string& why)
    {
      std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
      if (!out)
      {
        why = "cannot create the file";
        return false;
      }
      mocap::bvh::WriteDocument(out, doc, motion.data(), static_cast<std::size_t>(F), frameTime,
                                decimals);
      out.close();
      if (!out)
      {
        why = "writing the file failed";
        return false;
      }
      return true;
    },
    error);
  if (!written)
  {
    fail(vtkErrorCode::CannotOpenFileError, error);
    return;
  }
  this->UpdateProgress(1.0);
}
