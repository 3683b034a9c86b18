<ServerManagerConfiguration>
  <!-- MocapVTK's take readers. Each reader proxy is a vtkMocapAnimatedTakeReader that runs one
       MocapVTK reader (sub-proxy "Reader"), for a take without bones vtkMocapBodyJoints
       (sub-proxy "BodyJoints", when UseBodyJoints is on and a body map recognises the take) and
       vtkMocapSkeleton (sub-proxy "Skeleton"), so a
       take opened with File > Open plays as an animation: output 0 is the skeleton at the
       current time, output 1 the whole take (the input of the Motion Capture filters), output 2
       the analog channels (C3D, HDF5; empty for the other formats). -->
  <ProxyGroup name="mocap_internal_readers">
    <SourceProxy name="MocapBVHReaderCore" class="vtkMocapBVHReader">
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The Biovision hierarchy (BVH) take file to read.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FileUnits" command="SetFileUnits" number_of_elements="1"
        default_values="">
        <Documentation>The length unit the file's numbers are in: "" (unknown, the default),
          mm, cm, m, in or ft. BVH does not record it; converting needs it.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="OutputUnits" command="SetOutputUnits" number_of_elements="1"
        default_values="">
        <Documentation>The length unit to convert positions to: "" keeps the file's numbers
          (default), or mm, cm, m, in, ft (needs FileUnits).</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
        number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads for parsing and kinematics; 0 (default) uses all cores.
        </Documentation>
      </IntVectorProperty>
    </SourceProxy>
    <SourceProxy name="MocapC3DReaderCore" class="vtkMocapC3DReader">
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The C3D motion-capture take file to read.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="ReadAnalog" command="SetReadAnalog" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Read the analog channels into the Analog output (default on).
        </Documentation>
      </IntVectorProperty>
    </SourceProxy>
    <SourceProxy name="MocapTRCReaderCore" class="vtkMocapTRCReader">
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The TRC marker take file to read.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="OutputUnits" command="SetOutputUnits" number_of_elements="1"
        default_values="">
        <Documentation>The length unit to convert positions to: "" keeps the file's own unit
          (default), or mm, cm, m, in, ft.</Documentation>
      </StringVectorProperty>
    </SourceProxy>
    <SourceProxy name="MocapHDF5ReaderCore" class="vtkMocapHDF5Reader">
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The MocapVTK take file (HDF5) file to read.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TakeName" command="SetTakeName" number_of_elements="1"
        default_values="">
        <Documentation>The take to read from a file holding several; "" (default) reads the
          first take in the file.</Documentation>
      </StringVectorProperty>
    </SourceProxy>
    <SourceProxy name="MocapSensorTableReaderCore" class="vtkMocapSensorTableReader">
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The MocapVTK sensor table (CSV, TSV) file to read.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="OutputUnits" command="SetOutputUnits" number_of_elements="1"
        default_values="">
        <Documentation>The length unit to convert positions to: "" keeps the file's own unit
          (default), or mm, cm, m, in, ft.</Documentation>
      </StringVectorProperty>
    </SourceProxy>
    <SourceProxy name="MocapOpenSimSTOReaderCore" class="vtkMocapOpenSimSTOReader">
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The OpenSim storage of IMU quaternions (.sto) file to read.</Documentation>
      </StringVectorProperty>
    </SourceProxy>
    <SourceProxy name="MocapSkeletonCore" class="vtkMocapSkeleton">
      <IntVectorProperty name="KeepMissingBones" command="SetKeepMissingBones"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the bones with a missing end (default off: a bone whose end is
          missing at the current frame is left out, so a gap draws no line).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PointNames" command="SetPointNames" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Also the joint names as point data JointName (default off: a string
          point array makes Temporal Interpolator fail; the names are in field data JointNames,
          indexed by point data JointIndex).</Documentation>
      </IntVectorProperty>
    </SourceProxy>
    <SourceProxy name="MocapBodyJointsCore" class="vtkMocapBodyJoints">
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="MocapBVHReader" class="vtkMocapAnimatedTakeReader"
      label="Mocap BVH Reader">
      <Documentation
        short_help="Reads a Biovision hierarchy (BVH) take as an animated take.">
        Output 0 (Skeleton) is the take at the current time: joints as points, bones as lines,
        with the take's frame times as time steps. Output 1 (Take) is the whole recording, the
        input of the Motion Capture filters. Output 2 (Analog) holds analog channels where the
        format has them.
      </Documentation>
      <SubProxy command="SetReader">
        <Proxy name="Reader" proxygroup="mocap_internal_readers"
          proxyname="MocapBVHReaderCore"/>
        <ExposedProperties>
          <Property name="FileName"/>
          <Property name="FileUnits"/>
          <Property name="OutputUnits"/>
          <Property name="NumberOfThreads"/>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetSkeleton">
        <Proxy name="Skeleton" proxygroup="mocap_internal_readers"
          proxyname="MocapSkeletonCore"/>
        <ExposedProperties>
          <Property name="KeepMissingBones"/>
          <Property name="PointNames" panel_visibility="advanced"/>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetBodyJoints">
        <Proxy name="BodyJoints" proxygroup="mocap_internal_readers"
          proxyname="MocapBodyJointsCore"/>
      </SubProxy>
      <IntVectorProperty name="UseBodyJoints" command="SetUseBodyJoints" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>For a take without bones (markers, sensors): show the body model's 15
          joints with their bones (Body Joints, automatic body map) in the Skeleton output when
          a body map recognises the take (default on); the Take output keeps the markers.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" repeatable="1" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The take's frame times (s): each frame's own time where the file keeps
          one (FrameTimes), else StartTime + frame / FrameRate.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Skeleton" index="0"/>
      <OutputPort name="Take" index="1"/>
      <OutputPort name="Analog" index="2"/>
      <Hints>
        <ReaderFactory extensions="bvh" file_description="Biovision hierarchy (BVH) take"/>
        <Representation port="1" view="RenderView" type="Points"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapC3DReader" class="vtkMocapAnimatedTakeReader"
      label="Mocap C3D Reader">
      <Documentation
        short_help="Reads a C3D motion-capture take as an animated take.">
        Output 0 (Skeleton) is the take at the current time: joints as points, bones as lines,
        with the take's frame times as time steps. Output 1 (Take) is the whole recording, the
        input of the Motion Capture filters. Output 2 (Analog) holds analog channels where the
        format has them.
      </Documentation>
      <SubProxy command="SetReader">
        <Proxy name="Reader" proxygroup="mocap_internal_readers"
          proxyname="MocapC3DReaderCore"/>
        <ExposedProperties>
          <Property name="FileName"/>
          <Property name="ReadAnalog"/>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetSkeleton">
        <Proxy name="Skeleton" proxygroup="mocap_internal_readers"
          proxyname="MocapSkeletonCore"/>
        <ExposedProperties>
          <Property name="KeepMissingBones"/>
          <Property name="PointNames" panel_visibility="advanced"/>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetBodyJoints">
        <Proxy name="BodyJoints" proxygroup="mocap_internal_readers"
          proxyname="MocapBodyJointsCore"/>
      </SubProxy>
      <IntVectorProperty name="UseBodyJoints" command="SetUseBodyJoints" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>For a take without bones (markers, sensors): show the body model's 15
          joints with their bones (Body Joints, automatic body map) in the Skeleton output when
          a body map recognises the take (default on); the Take output keeps the markers.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" repeatable="1" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The take's frame times (s): each frame's own time where the file keeps
          one (FrameTimes), else StartTime + frame / FrameRate.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Skeleton" index="0"/>
      <OutputPort name="Take" index="1"/>
      <OutputPort name="Analog" index="2"/>
      <Hints>
        <ReaderFactory extensions="c3d" file_description="C3D motion-capture take"/>
        <Representation port="1" view="RenderView" type="Points"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapTRCReader" class="vtkMocapAnimatedTakeReader"
      label="Mocap TRC Reader">
      <Documentation
        short_help="Reads a TRC marker take as an animated take.">
        Output 0 (Skeleton) is the take at the current time: joints as points, bones as lines,
        with the take's frame times as time steps. Output 1 (Take) is the whole recording, the
        input of the Motion Capture filters. Output 2 (Analog) holds analog channels where the
        format has them.
      </Documentation>
      <SubProxy command="SetReader">
        <Proxy name="Reader" proxygroup="mocap_internal_readers"
          proxyname="MocapTRCReaderCore"/>
        <ExposedProperties>
          <Property name="FileName"/>
          <Property name="OutputUnits"/>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetSkeleton">
        <Proxy name="Skeleton" proxygroup="mocap_internal_readers"
          proxyname="MocapSkeletonCore"/>
        <ExposedProperties>
          <Property name="KeepMissingBones"/>
          <Property name="PointNames" panel_visibility="advanced"/>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetBodyJoints">
        <Proxy name="BodyJoints" proxygroup="mocap_internal_readers"
          proxyname="MocapBodyJointsCore"/>
      </SubProxy>
      <IntVectorProperty name="UseBodyJoints" command="SetUseBodyJoints" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>For a take without bones (markers, sensors): show the body model's 15
          joints with their bones (Body Joints, automatic body map) in the Skeleton output when
          a body map recognises the take (default on); the Take output keeps the markers.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" repeatable="1" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The take's frame times (s): each frame's own time where the file keeps
          one (FrameTimes), else StartTime + frame / FrameRate.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Skeleton" index="0"/>
      <OutputPort name="Take" index="1"/>
      <OutputPort name="Analog" index="2"/>
      <Hints>
        <ReaderFactory extensions="trc" file_description="TRC marker take"/>
        <Representation port="1" view="RenderView" type="Points"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapHDF5Reader" class="vtkMocapAnimatedTakeReader"
      label="Mocap HDF5 Reader">
      <Documentation
        short_help="Reads a MocapVTK take file (HDF5) as an animated take.">
        Output 0 (Skeleton) is the take at the current time: joints as points, bones as lines,
        with the take's frame times as time steps. Output 1 (Take) is the whole recording, the
        input of the Motion Capture filters. Output 2 (Analog) holds analog channels where the
        format has them.
      </Documentation>
      <SubProxy command="SetReader">
        <Proxy name="Reader" proxygroup="mocap_internal_readers"
          proxyname="MocapHDF5ReaderCore"/>
        <ExposedProperties>
          <Property name="FileName"/>
          <Property name="TakeName"/>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetSkeleton">
        <Proxy name="Skeleton" proxygroup="mocap_internal_readers"
          proxyname="MocapSkeletonCore"/>
        <ExposedProperties>
          <Property name="KeepMissingBones"/>
          <Property name="PointNames" panel_visibility="advanced"/>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetBodyJoints">
        <Proxy name="BodyJoints" proxygroup="mocap_internal_readers"
          proxyname="MocapBodyJointsCore"/>
      </SubProxy>
      <IntVectorProperty name="UseBodyJoints" command="SetUseBodyJoints" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>For a take without bones (markers, sensors): show the body model's 15
          joints with their bones (Body Joints, automatic body map) in the Skeleton output when
          a body map recognises the take (default on); the Take output keeps the markers.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" repeatable="1" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The take's frame times (s): each frame's own time where the file keeps
          one (FrameTimes), else StartTime + frame / FrameRate.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Skeleton" index="0"/>
      <OutputPort name="Take" index="1"/>
      <OutputPort name="Analog" index="2"/>
      <Hints>
        <ReaderFactory extensions="h5" file_description="MocapVTK take file (HDF5)"/>
        <Representation port="1" view="RenderView" type="Points"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapSensorTableReader" class="vtkMocapAnimatedTakeReader"
      label="Mocap Sensor Table Reader">
      <Documentation
        short_help="Reads a MocapVTK sensor table (CSV, TSV) as an animated take.">
        Output 0 (Skeleton) is the take at the current time: joints as points, bones as lines,
        with the take's frame times as time steps. Output 1 (Take) is the whole recording, the
        input of the Motion Capture filters. Output 2 (Analog) holds analog channels where the
        format has them.
      </Documentation>
      <SubProxy command="SetReader">
        <Proxy name="Reader" proxygroup="mocap_internal_readers"
          proxyname="MocapSensorTableReaderCore"/>
        <ExposedProperties>
          <Property name="FileName"/>
          <Property name="OutputUnits"/>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetSkeleton">
        <Proxy name="Skeleton" proxygroup="mocap_internal_readers"
          proxyname="MocapSkeletonCore"/>
        <ExposedProperties>
          <Property name="KeepMissingBones"/>
          <Property name="PointNames" panel_visibility="advanced"/>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetBodyJoints">
        <Proxy name="BodyJoints" proxygroup="mocap_internal_readers"
          proxyname="MocapBodyJointsCore"/>
      </SubProxy>
      <IntVectorProperty name="UseBodyJoints" command="SetUseBodyJoints" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>For a take without bones (markers, sensors): show the body model's 15
          joints with their bones (Body Joints, automatic body map) in the Skeleton output when
          a body map recognises the take (default on); the Take output keeps the markers.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" repeatable="1" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The take's frame times (s): each frame's own time where the file keeps
          one (FrameTimes), else StartTime + frame / FrameRate.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Skeleton" index="0"/>
      <OutputPort name="Take" index="1"/>
      <OutputPort name="Analog" index="2"/>
      <Hints>
        <ReaderFactory extensions="csv tsv" file_description="MocapVTK sensor table (CSV, TSV)"/>
        <Representation port="1" view="RenderView" type="Points"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapOpenSimSTOReader" class="vtkMocapAnimatedTakeReader"
      label="Mocap OpenSim STO Reader">
      <Documentation
        short_help="Reads an OpenSim storage of IMU quaternions (.sto) as an animated take.">
        Output 0 (Skeleton) is the take at the current time: joints as points, bones as lines,
        with the take's frame times as time steps. Output 1 (Take) is the whole recording, the
        input of the Motion Capture filters. Output 2 (Analog) holds analog channels where the
        format has them.
      </Documentation>
      <SubProxy command="SetReader">
        <Proxy name="Reader" proxygroup="mocap_internal_readers"
          proxyname="MocapOpenSimSTOReaderCore"/>
        <ExposedProperties>
          <Property name="FileName"/>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetSkeleton">
        <Proxy name="Skeleton" proxygroup="mocap_internal_readers"
          proxyname="MocapSkeletonCore"/>
        <ExposedProperties>
          <Property name="KeepMissingBones"/>
          <Property name="PointNames" panel_visibility="advanced"/>
        </ExposedProperties>
      </SubProxy>
      <SubProxy command="SetBodyJoints">
        <Proxy name="BodyJoints" proxygroup="mocap_internal_readers"
          proxyname="MocapBodyJointsCore"/>
      </SubProxy>
      <IntVectorProperty name="UseBodyJoints" command="SetUseBodyJoints" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>For a take without bones (markers, sensors): show the body model's 15
          joints with their bones (Body Joints, automatic body map) in the Skeleton output when
          a body map recognises the take (default on); the Take output keeps the markers.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" repeatable="1" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The take's frame times (s): each frame's own time where the file keeps
          one (FrameTimes), else StartTime + frame / FrameRate.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Skeleton" index="0"/>
      <OutputPort name="Take" index="1"/>
      <OutputPort name="Analog" index="2"/>
      <Hints>
        <ReaderFactory extensions="sto"
          file_description="OpenSim storage of IMU quaternions (.sto)"/>
        <Representation port="1" view="RenderView" type="Points"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
