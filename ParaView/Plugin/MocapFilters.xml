<ServerManagerConfiguration>
  <!-- MocapVTK's filters, in the Filters menu's "Motion Capture" category. Whole-take filters
       take a reader's Take output (port 1); the Skeleton filter makes any take animate. -->
  <ProxyGroup name="mocap_internal_filters">
    <Proxy name="MocapBodyMapCore" class="vtkMocapBodyMap">
      <StringVectorProperty name="BuiltinName" command="SetBuiltinName" number_of_elements="1"
        default_values="auto">
        <StringListDomain name="list">
          <String value="auto"/>
          <String value="sensor-rig"/>
          <String value="mixamo"/>
          <String value="cmu"/>
          <String value="biovision"/>
          <String value="mocapbank"/>
          <String value="plug-in-gait"/>
        </StringListDomain>
        <Documentation>The built-in body map: auto (default) picks the first that fits the
          take's joint names.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="JSON" command="SetJSON" number_of_elements="1"
        default_values="">
        <Hints>
          <Widget type="multi_line"/>
        </Hints>
        <Documentation>A user body map as JSON text (Documentation/MotionIndex.md); when not
          empty it wins over BuiltinName. Empty by default.</Documentation>
      </StringVectorProperty>
    </Proxy>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="MocapSkeleton" class="vtkMocapSkeleton" label="Skeleton At Time">
      <Documentation
        short_help="The take at the current time: joints as points, bones as lines; animates.">
        The take at the animation time (the nearest frame): joints as points, one line per bone
        from JointParents, point data Orientation, Valid, JointIndex, Side, Head (JointName
        with PointNames); field data JointNames.
        Publishes the take's frame times as time steps; only this filter re-runs when the time
        changes. The readers already end in it (their Skeleton output); use it after a take
        filter.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A take (vtkPolyData): a reader's Take output or a take filter's
          output.</Documentation>
      </InputProperty>
      <IntVectorProperty name="KeepMissingBones" command="SetKeepMissingBones"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the bones with a missing end (default off: a bone whose end is missing
          at the current frame is left out).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PointNames" command="SetPointNames" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Also the joint names as point data JointName (default off: a string
          point array makes Temporal Interpolator fail; the names are in field data JointNames,
          indexed by point data JointIndex).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TimestepValues" repeatable="1" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The take's frame times (s).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapTrajectories" class="vtkMocapTrajectories" label="Trajectories">
      <Documentation
        short_help="The paths of chosen joints over a time window, as polylines split at gaps.">
        One polyline per joint and run of frames where the joint is present (Valid != 0); point
        data Time and Valid, cell data JointIndex and JointName.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A take (vtkPolyData): a reader's Take output or a take filter's
          output.</Documentation>
      </InputProperty>
      <StringVectorProperty name="Joints" command="SetJoints" number_of_elements="1"
        default_values="">
        <Documentation>Comma-separated joint names; "" (default) draws every joint. An unknown
          name is an error.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="StartTime" command="SetStartTime"
        number_of_elements="1" default_values="0">
        <Documentation>Start of the time window (s, default 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EndTime" command="SetEndTime"
        number_of_elements="1" default_values="-1">
        <Documentation>End of the time window (s); below StartTime (default -1) the window is
          the whole take.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapMotionIndex" class="vtkMocapMotionIndex" label="Motion Index">
      <Documentation
        short_help="The motion index of a take: feature angles, one row per body feature.">
        An image of frames x rows: x is time (s), y the feature row (RightHand, LeftHand,
        RightElbow, LeftElbow, Waist, RightKnee, LeftKnee, RightFoot, LeftFoot by default).
        Point data Angle (degrees) and Colour (red positive, yellow zero, green negative; show
        it with Map Scalars off); field data RowNames.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A take (vtkPolyData): a reader's Take output or a take filter's
          output.</Documentation>
      </InputProperty>
      <IntVectorProperty name="PlaneNormal" command="SetPlaneNormal"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="X"/>
          <Entry value="1" text="Y"/>
          <Entry value="2" text="Z"/>
        </EnumerationDomain>
        <Documentation>The axis of the back (arms) or waist (legs) frame that is the normal of the
          plane the angles are measured from: X (default, the yz-plane as in the paper), Y
          (elevation) or Z (forward).</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="Rows" command="SetRows" number_of_elements="1"
        default_values="">
        <Documentation>Comma-separated row names in the order wanted; "" (default) gives all
          nine rows in the paper's order.</Documentation>
      </StringVectorProperty>
      <SubProxy command="SetBodyMap">
        <Proxy name="BodyMap" proxygroup="mocap_internal_filters" proxyname="MocapBodyMapCore"/>
        <ExposedProperties>
          <Property name="BuiltinName" exposed_name="BodyMap"/>
          <Property name="JSON" exposed_name="BodyMapJSON" panel_visibility="advanced"/>
        </ExposedProperties>
      </SubProxy>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapIndexDerivative" class="vtkMocapIndexDerivative"
      label="Motion Index Derivative">
      <Documentation
        short_help="Differentiates a motion index along time (velocity, then acceleration).">
        PaperColour mode (Kihira and Saitoh): D = dR - dG from the index colours, stretched
        per row with its extremes. Physical mode: the Savitzky-Golay derivative of the angles in
        degrees/s (or degrees/s^2 when applied twice), coloured against a fixed scale.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>A motion index (Motion Index output) or a differentiated one.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Mode" command="SetMode"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="PaperColour"/>
          <Entry value="1" text="Physical"/>
        </EnumerationDomain>
        <Documentation>PaperColour (default): the paper's colour differences; Physical:
          derivatives of the angles.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingWindow" command="SetSmoothingWindow"
        number_of_elements="1" default_values="0.125">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>The Savitzky-Golay window in seconds (Physical mode; default
          0.125).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="VelocityScale" command="SetVelocityScale"
        number_of_elements="1" default_values="360">
        <DoubleRangeDomain name="range" min="1e-09" max="1000000000000.0"/>
        <Documentation>Angular velocity coloured full red or green (degrees/s, default
          360).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AccelerationScale" command="SetAccelerationScale"
        number_of_elements="1" default_values="7200">
        <DoubleRangeDomain name="range" min="1e-09" max="1000000000000000.0"/>
        <Documentation>Angular acceleration coloured full red or green (degrees/s^2, default
          7200).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapIndexStrip" class="vtkMocapIndexStrip" label="Motion Index Strip">
      <Documentation
        short_help="Makes a motion index into a picture, rows of RowHeight pixels.">
        The index (or a derivative) as an RGB picture ready for PNG: each row RowHeight pixels
        tall, the first row (RightHand by default) at the top, optionally binned in time to
        TargetWidth pixels.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>A motion index (Motion Index output) or a differentiated one.</Documentation>
      </InputProperty>
      <IntVectorProperty name="RowHeight" command="SetRowHeight"
        number_of_elements="1" default_values="8">
        <IntRangeDomain name="range" min="1" max="4096"/>
        <Documentation>Pixels per row (default 8).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TargetWidth" command="SetTargetWidth"
        number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="16777216"/>
        <Documentation>Width in pixels to bin the frames into; 0 (default) keeps one pixel per
          frame.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapKeyFrames" class="vtkMocapKeyFrames" label="Key Frames">
      <Documentation
        short_help="Picks the frames where the motion changes most, from a motion index.">
        A table of key frames (Frame, Time, Score): local maxima of the summed, per-row normalised
        angular acceleration, at least MinimumSpacing apart.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>A motion index (Motion Index output).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MinimumSpacing" command="SetMinimumSpacing"
        number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0" max="1000000000.0"/>
        <Documentation>Least time between two key frames (s, default 0.25).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Threshold" command="SetThreshold"
        number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Least score as a fraction of the largest (default 0.25).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="MaximumNumberOfKeyFrames" command="SetMaximumNumberOfKeyFrames"
        number_of_elements="1" default_values="32">
        <IntRangeDomain name="range" min="0" max="1073741824"/>
        <Documentation>At most this many key frames (default 32; 0: no limit).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingWindow" command="SetSmoothingWindow"
        number_of_elements="1" default_values="0.125">
        <DoubleRangeDomain name="range" min="0" max="10"/>
        <Documentation>The Savitzky-Golay window in seconds (default 0.125).</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
        <View type="SpreadSheetView"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapExtractFrames" class="vtkMocapExtractFrames" label="Extract Frames">
      <Documentation
        short_help="Copies a range of frames of a take, with everything that belongs to them.">
        Frames [Begin, End) of the take with their times, events, analog samples and C3D frame
        parameters; a History line records the edit.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The take to edit (a reader's Take output or a take filter's
          output).</Documentation>
      </InputProperty>
      <InputProperty name="Analog" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Its analog table (a reader's Analog output), optional: cut and pasted with
          the frames.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Begin" command="SetBegin" number_of_elements="1"
        default_values="0">
        <Documentation>First frame of the range (a frame number from 0, or seconds with
          RangeInSeconds; default 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="End" command="SetEnd" number_of_elements="1"
        default_values="-1">
        <Documentation>End of the range, not included (frames or seconds; -1, the default, is the
          end of the take).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RangeInSeconds" command="SetRangeInSeconds" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Begin and End are seconds in the take's time, not frame numbers (default
          off).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Take" index="0"/>
      <OutputPort name="Analog" index="1"/>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapRemoveFrames" class="vtkMocapRemoveFrames" label="Remove Frames">
      <Documentation
        short_help="Cuts a range of frames out of a take and closes it up, blending the seam.">
        The take without frames [Begin, End): the frames after the cut move up, the seam is
        re-interpolated over BlendFrames frames each side (Valid 2), and with Align the rest is
        turned and moved so the root continues its path.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The take to edit (a reader's Take output or a take filter's
          output).</Documentation>
      </InputProperty>
      <InputProperty name="Analog" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Its analog table (a reader's Analog output), optional: cut and pasted with
          the frames.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="Begin" command="SetBegin" number_of_elements="1"
        default_values="0">
        <Documentation>First frame of the range (a frame number from 0, or seconds with
          RangeInSeconds; default 0).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="End" command="SetEnd" number_of_elements="1"
        default_values="-1">
        <Documentation>End of the range, not included (frames or seconds; -1, the default, is the
          end of the take).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RangeInSeconds" command="SetRangeInSeconds" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Begin and End are seconds in the take's time, not frame numbers (default
          off).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Align" command="SetAlign" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Turn and move the frames after the cut so the root continues its path
          (default on).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BlendFrames" command="SetBlendFrames" number_of_elements="1"
        default_values="5">
        <IntRangeDomain name="range" min="0" max="100000"/>
        <Documentation>Frames re-interpolated on each side of a seam, marked Valid 2
          (default 5).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Take" index="0"/>
      <OutputPort name="Analog" index="1"/>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapInsertTake" class="vtkMocapInsertTake" label="Insert Take">
      <Documentation
        short_help="Pastes a take (the clip) into another before a frame, blending both seams.">
        The take's frames before At, then the clip (resampled to the take's rate if needed),
        then the rest; with Align the clip continues from the take's root position and heading.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The take to edit (a reader's Take output or a take filter's
          output).</Documentation>
      </InputProperty>
      <InputProperty name="Clip" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The take to paste in (same joints).</Documentation>
      </InputProperty>
      <InputProperty name="Analog" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Its analog table (a reader's Analog output), optional: cut and pasted with
          the frames.</Documentation>
      </InputProperty>
      <InputProperty name="ClipAnalog" port_index="3" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>The clip's analog table, optional.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="At" command="SetAt" number_of_elements="1"
        default_values="0">
        <Documentation>Paste before this frame (or second, with AtInSeconds); negative appends
          (default 0).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="AtInSeconds" command="SetAtInSeconds" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>At is in seconds, not a frame number (default off).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Align" command="SetAlign" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Turn and move the clip to continue from the take's root (default
          on).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BlendFrames" command="SetBlendFrames" number_of_elements="1"
        default_values="5">
        <IntRangeDomain name="range" min="0" max="100000"/>
        <Documentation>Frames re-interpolated on each side of a seam, marked Valid 2
          (default 5).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Take" index="0"/>
      <OutputPort name="Analog" index="1"/>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapConcatenateTakes" class="vtkMocapConcatenateTakes"
      label="Concatenate Takes">
      <Documentation
        short_help="Joins two takes with the same joints, one after the other, blending the seam.">
        The frames of the first take, then those of the second (resampled to the first's rate
        if it differs); with Align the second continues from the first's last root position and
        heading.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The first take.</Documentation>
      </InputProperty>
      <InputProperty name="SecondTake" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The take that follows (same joints).</Documentation>
      </InputProperty>
      <InputProperty name="Analog" port_index="2" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Its analog table (a reader's Analog output), optional: cut and pasted with
          the frames.</Documentation>
      </InputProperty>
      <InputProperty name="SecondAnalog" port_index="3" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>The second take's analog table, optional.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Align" command="SetAlign" number_of_elements="1"
        default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Turn and move the second take to continue from the first (default
          on).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BlendFrames" command="SetBlendFrames" number_of_elements="1"
        default_values="5">
        <IntRangeDomain name="range" min="0" max="100000"/>
        <Documentation>Frames re-interpolated on each side of a seam, marked Valid 2
          (default 5).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Take" index="0"/>
      <OutputPort name="Analog" index="1"/>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapResample" class="vtkMocapResample" label="Resample Take">
      <Documentation
        short_help="Resamples a take to a new frame rate (cubic positions, slerp orientations).">
        The take at FrameRate Hz over the same duration (Catmull-Rom positions, slerp
        orientations; samples on the input's grid are the input's, the others Valid 2).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The take to edit (a reader's Take output or a take filter's
          output).</Documentation>
      </InputProperty>
      <InputProperty name="Analog" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Its analog table (a reader's Analog output), optional: cut and pasted with
          the frames.</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="FrameRate" command="SetFrameRate" number_of_elements="1"
        default_values="60">
        <DoubleRangeDomain name="range" min="0.001" max="100000"/>
        <Documentation>The new frame rate in Hz (the class has no default; the proxy's is
          60).</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Take" index="0"/>
      <OutputPort name="Analog" index="1"/>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapGapFill" class="vtkMocapGapFill" label="Gap Fill">
      <Documentation
        short_help="Fills the gaps of a take (Valid 0 samples); filled samples are Valid 2.">
        Positions by the chosen method, orientations by shortest-path slerp, segment lengths
        restored along JointParents; measured samples unchanged. Output 1 is a table with one
        row per gap (joint, first and last frame, method, filled or why not).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>The take with gaps (a reader's Take output).</Documentation>
      </InputProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto"/>
          <Entry value="1" text="Bezier"/>
          <Entry value="2" text="Linear"/>
          <Entry value="3" text="CubicSpline"/>
          <Entry value="4" text="Pchip"/>
          <Entry value="5" text="Rigid"/>
          <Entry value="6" text="Pca"/>
        </EnumerationDomain>
        <Documentation>How positions are filled (default Auto).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AlphaMode" command="SetAlphaMode" number_of_elements="1"
        default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Given"/>
          <Entry value="1" text="Auto"/>
          <Entry value="2" text="Fit"/>
        </EnumerationDomain>
        <Documentation>The Bezier alpha: Given (Alpha), Auto (default: velocity continuous)
          or Fit.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Alpha" command="SetAlpha" number_of_elements="1"
        default_values="5">
        <Documentation>The Bezier alpha when AlphaMode is Given (default 5).</Documentation>
      </DoubleVectorProperty>
      <IdTypeVectorProperty name="MaxGap" command="SetMaxGap" number_of_elements="1"
        default_values="0">
        <Documentation>Longest gap filled, in frames; 0 (default) is no limit.</Documentation>
      </IdTypeVectorProperty>
      <IntVectorProperty name="RestoreSegmentLengths" command="SetRestoreSegmentLengths"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Restore segment lengths, walking the skeleton from the root (default
          on).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="CorrectOrientations" command="SetCorrectOrientations"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Turn filled orientations onto their bones (default on).</Documentation>
      </IntVectorProperty>
      <OutputPort name="Take" index="0"/>
      <OutputPort name="Gaps" index="1"/>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapBodyJoints" class="vtkMocapBodyJoints" label="Body Joints">
      <Documentation
        short_help="Any recognised take as the body model's 15 joints, with bones.">
        A take of the body model's 15 roles (Waist, Back, Head, shoulders, elbows, hands, hips,
        knees, feet) with JointParents rooted at the Waist, from a marker set, sensor rig or
        skeleton the body map recognises: a marker take gets bones. Valid 1 copies a measured
        sample, 2 is computed, 0 a role the take lacks. The readers' Skeleton output already
        goes through it for a take without bones (their UseBodyJoints property).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A take (vtkPolyData): a reader's Take output or a take filter's
          output.</Documentation>
      </InputProperty>
      <SubProxy command="SetBodyMap">
        <Proxy name="BodyMap" proxygroup="mocap_internal_filters" proxyname="MocapBodyMapCore"/>
        <ExposedProperties>
          <Property name="BuiltinName" exposed_name="BodyMap"/>
          <Property name="JSON" exposed_name="BodyMapJSON" panel_visibility="advanced"/>
        </ExposedProperties>
      </SubProxy>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapJointAngles" class="vtkMocapJointAngles" label="Joint Angles">
      <Documentation
        short_help="Flexion, abduction and rotation of hips, knees, ankles, shoulders, elbows.">
        A table, one row per frame: frame, time, then Joint.flexion, Joint.abduction and
        Joint.rotation in degrees for the left and right hip, knee, ankle, shoulder and elbow
        (ISB joint coordinate systems; NaN where a joint cannot be computed). Show it in a Line
        Chart View with time as the X array.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A take: a skeleton with orientations (BVH) or a Plug-in-Gait-style
          lower-body marker take.</Documentation>
      </InputProperty>
      <IntVectorProperty name="Source" command="SetSource" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto"/>
          <Entry value="1" text="Skeleton"/>
          <Entry value="2" text="Markers"/>
        </EnumerationDomain>
        <Documentation>Where the segment frames come from: Auto (default: the skeleton's
          orientations when the take has them and a body map fits, else the markers),
          Skeleton or Markers.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
        <View type="XYChartView"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapJointLimits" class="vtkMocapJointLimits" label="Joint Limits">
      <Documentation
        short_help="Brings joints outside their range of motion back to the nearest limit.">
        Output 0: the take with every joint angle inside its range (the distal segment and
        everything below it turned about the joint centre, so segment lengths are kept; moved
        samples Valid 2, field data ClampedSamples). Output 1: one row per clamped angle
        (frame, joint, angle, value, limit, degrees outside, correcting rotation).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <Documentation>A skeleton take with orientations (e.g. a BVH reader's Take
          output).</Documentation>
      </InputProperty>
      <StringVectorProperty name="LimitsFile" command="SetLimitsFile" number_of_elements="1"
        default_values="">
        <FileListDomain name="files"/>
        <Documentation>A JSON file of limits applied over the default table of AAOS normal
          values ("Joint.angle": [min, max] in degrees, or null); "" (default) uses the table
          alone.</Documentation>
      </StringVectorProperty>
      <OutputPort name="Take" index="0"/>
      <OutputPort name="Clamped" index="1"/>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="MocapIndexTable" class="vtkMocapIndexTable" label="Motion Index Table">
      <Documentation
        short_help="A motion index as a table: a time column and one column per row name.">
        The values of a motion index (angles, D) or of its derivative as a table, one row per
        frame: time (s), then one column named after each index row (RightHand, LeftHand, ...),
        so a Line Chart View or the spreadsheet shows the rows by name.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>A Motion Index or Motion Index Derivative output.</Documentation>
      </InputProperty>
      <Hints>
        <ShowInMenu category="Motion Capture"/>
        <View type="XYChartView"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
