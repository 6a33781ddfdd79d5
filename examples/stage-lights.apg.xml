<?xml version="1.0" encoding="UTF-8"?>
<AnimationPlaygroundFile Version="7">
  <Scene>
    <Time FrameStart="0" FrameEnd="72" FrameCurrent="0" FramesPerSecond="24"/>
    <Render Width="1280" Height="720" Camera="25" Antialias="1" Shadows="1" Helpers="0"><Background r="0.16470588235294117" g="0.17647058823529413" b="0.2"/></Render>
    <ObjectIndex>
      <Object Type="Plane" Id="1" Name="Stage" Visible="1" RotationMode="XYZ">
        <Color r="0.7353569830524495" g="0.7353569830524495" b="0.7353569830524495"/>
        <CurrentTransformation><Vector3D x="0" y="0" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="12" y="1" z="12"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <KeyframeIndex>
        </KeyframeIndex>
      </Object>
      <Object Type="Sphere" Id="2" Name="Ball" Visible="1" RotationMode="QUATERNION">
        <Color r="0.9063317533440594" g="0.9063317533440594" b="0.9063317533440594"/>
        <CurrentTransformation><Vector3D x="0" y="1" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <KeyframeIndex>
          <Channel Type="QUATERNION_W" Extrapolation="CONSTANT">
            <Keyframe Id="12" Frame="0" Value="1" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="13" Frame="72" Value="0" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
          <Channel Type="QUATERNION_Y" Extrapolation="CONSTANT">
            <Keyframe Id="14" Frame="0" Value="0" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="15" Frame="72" Value="1" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
          <Channel Type="COLOR_R" Extrapolation="CONSTANT">
            <Keyframe Id="3" Frame="0" Value="0.9" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="4" Frame="36" Value="0.2" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="5" Frame="72" Value="0.9" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
          <Channel Type="COLOR_G" Extrapolation="CONSTANT">
            <Keyframe Id="6" Frame="0" Value="0.3" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="7" Frame="36" Value="0.6" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="8" Frame="72" Value="0.3" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
          <Channel Type="COLOR_B" Extrapolation="CONSTANT">
            <Keyframe Id="9" Frame="0" Value="0.1" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="10" Frame="36" Value="0.9" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="11" Frame="72" Value="0.1" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
        </KeyframeIndex>
      </Object>
      <Object Type="SpotLight" Id="16" Name="Spot" Visible="1" RotationMode="XYZ">
        <Color r="1" g="1" b="1"/>
        <CurrentTransformation><Vector3D x="0" y="6" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="-90" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <Value Channel="SPOT_SIZE" Value="50"/>
        <KeyframeIndex>
          <Channel Type="INTENSITY" Extrapolation="CONSTANT">
            <Keyframe Id="17" Frame="0" Value="20" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="18" Frame="36" Value="150" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="19" Frame="72" Value="20" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
          <Channel Type="SPOT_SIZE" Extrapolation="CONSTANT">
            <Keyframe Id="20" Frame="0" Value="30" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="21" Frame="36" Value="70" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="22" Frame="72" Value="30" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
        </KeyframeIndex>
      </Object>
      <Object Type="PointLight" Id="23" Name="Fill" Visible="1" RotationMode="XYZ">
        <Color r="0.6" g="0.7" b="1"/>
        <CurrentTransformation><Vector3D x="-4" y="3" z="4"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <Value Channel="INTENSITY" Value="15"/>
        <KeyframeIndex>
        </KeyframeIndex>
      </Object>
      <Object Type="Locator" Id="24" Name="Look here" Visible="1" RotationMode="XYZ">
        <Color r="1" g="1" b="0"/>
        <CurrentTransformation><Vector3D x="0" y="1" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <KeyframeIndex>
        </KeyframeIndex>
      </Object>
      <Object Type="Camera" Id="25" Name="Camera" Visible="1" RotationMode="XYZ" Target="24">
        <Color r="0.9063317533440594" g="0.9063317533440594" b="0.9063317533440594"/>
        <CurrentTransformation><Vector3D x="0" y="3" z="9"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <Value Channel="LENS" Value="24"/>
        <KeyframeIndex>
          <Channel Type="LENS" Extrapolation="CONSTANT">
            <Keyframe Id="26" Frame="0" Value="24" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="27" Frame="72" Value="60" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
        </KeyframeIndex>
      </Object>
    </ObjectIndex>
  </Scene>
</AnimationPlaygroundFile>
