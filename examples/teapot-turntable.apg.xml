<?xml version="1.0" encoding="UTF-8"?>
<AnimationPlaygroundFile Version="7">
  <Scene>
    <Time FrameStart="1" FrameEnd="96" FrameCurrent="0" FramesPerSecond="24"/>
    <Render Width="1280" Height="720" Camera="6" Antialias="1" Shadows="1" Helpers="0"><Background r="0.16470588235294117" g="0.17647058823529413" b="0.2"/></Render>
    <ObjectIndex>
      <Object Type="Teapot" Id="1" Name="Teapot" Visible="1" RotationMode="XYZ">
        <Color r="0.9309245449811874" g="0.48452920448170694" b="0.5370987304831942"/>
        <CurrentTransformation><Vector3D x="0" y="0.75" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <KeyframeIndex>
          <Channel Type="ROTATE_Y" Extrapolation="LINEAR">
            <Keyframe Id="2" Frame="1" Value="0" Handle="AUTO_CLAMPED" Interpolation="LINEAR"/>
            <Keyframe Id="3" Frame="96" Value="360" Handle="AUTO_CLAMPED" Interpolation="LINEAR"/>
          </Channel>
        </KeyframeIndex>
      </Object>
      <Object Type="Cube" Id="4" Name="Turntable" Visible="1" RotationMode="XYZ">
        <Color r="0.9063317533440594" g="0.9063317533440594" b="0.9063317533440594"/>
        <CurrentTransformation><Vector3D x="0" y="0.1" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="3" y="0.2" z="3"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <KeyframeIndex>
        </KeyframeIndex>
      </Object>
      <Object Type="Locator" Id="5" Name="Look here" Visible="1" RotationMode="XYZ">
        <Color r="1" g="1" b="0"/>
        <CurrentTransformation><Vector3D x="0" y="1" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <KeyframeIndex>
        </KeyframeIndex>
      </Object>
      <Object Type="Camera" Id="6" Name="Orbit camera" Visible="1" RotationMode="XYZ" Target="5">
        <Color r="0.9063317533440594" g="0.9063317533440594" b="0.9063317533440594"/>
        <CurrentTransformation><Vector3D x="0" y="3" z="8"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <Value Channel="LENS" Value="28"/>
        <KeyframeIndex>
          <Channel Type="TRANSLATE_X" Extrapolation="CONSTANT">
            <Keyframe Id="7" Frame="1" Value="-6" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="8" Frame="48" Value="6" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="9" Frame="96" Value="-6" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
          <Channel Type="TRANSLATE_Y" Extrapolation="CONSTANT">
            <Keyframe Id="10" Frame="1" Value="2" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="11" Frame="48" Value="4" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="12" Frame="96" Value="2" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
        </KeyframeIndex>
      </Object>
    </ObjectIndex>
  </Scene>
</AnimationPlaygroundFile>
