<?xml version="1.0" encoding="UTF-8"?>
<AnimationPlaygroundFile Version="7">
  <Scene>
    <Time FrameStart="0" FrameEnd="48" FrameCurrent="0" FramesPerSecond="24"/>
    <Render Width="1280" Height="720" Camera="40" Antialias="1" Shadows="1" Helpers="0"><Background r="0.16470588235294117" g="0.17647058823529413" b="0.2"/></Render>
    <ObjectIndex>
      <Object Type="Plane" Id="1" Name="Floor" Visible="1" RotationMode="XYZ">
        <Color r="0.6262096812245096" g="0.6421665015330558" b="0.6651850846308363"/>
        <CurrentTransformation><Vector3D x="0" y="0" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="16" y="1" z="6"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <KeyframeIndex>
        </KeyframeIndex>
      </Object>
      <Object Type="Sphere" Id="2" Name="Ball" Visible="1" RotationMode="XYZ">
        <Color r="1" g="0.7353569830524495" b="0"/>
        <CurrentTransformation><Vector3D x="-6" y="4" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="-0.5" z="0"/></Pivot>
        <KeyframeIndex>
          <Channel Type="TRANSLATE_X" Extrapolation="LINEAR">
            <Keyframe Id="3" Frame="0" Value="-6" Handle="AUTO_CLAMPED" Interpolation="LINEAR"/>
            <Keyframe Id="4" Frame="48" Value="6" Handle="AUTO_CLAMPED" Interpolation="LINEAR"/>
          </Channel>
          <Channel Type="TRANSLATE_Y" Extrapolation="CONSTANT">
            <Keyframe Id="5" Frame="0" Value="4" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="6" Frame="12" Value="0.5" Handle="FREE" Interpolation="BEZIER"><InTangent x="-4" y="2.3333333333333335"/><OutTangent x="4" y="1.6666666666666667"/></Keyframe>
            <Keyframe Id="7" Frame="24" Value="3" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="8" Frame="36" Value="0.5" Handle="FREE" Interpolation="BEZIER"><InTangent x="-4" y="1.6666666666666667"/><OutTangent x="4" y="1"/></Keyframe>
            <Keyframe Id="9" Frame="48" Value="2" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
          <Channel Type="SCALE_X" Extrapolation="CONSTANT">
            <Keyframe Id="19" Frame="0" Value="1" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="20" Frame="9" Value="0.921" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="21" Frame="12" Value="1.291" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="22" Frame="15" Value="0.933" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="23" Frame="19" Value="1" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="24" Frame="33" Value="0.945" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="25" Frame="36" Value="1.195" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="26" Frame="39" Value="0.953" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="27" Frame="43" Value="1" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
          <Channel Type="SCALE_Y" Extrapolation="CONSTANT">
            <Keyframe Id="10" Frame="0" Value="1" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="11" Frame="9" Value="1.18" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="12" Frame="12" Value="0.6" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="13" Frame="15" Value="1.15" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="14" Frame="19" Value="1" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="15" Frame="33" Value="1.12" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="16" Frame="36" Value="0.7" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="17" Frame="39" Value="1.1" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="18" Frame="43" Value="1" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
          <Channel Type="SCALE_Z" Extrapolation="CONSTANT">
            <Keyframe Id="28" Frame="0" Value="1" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="29" Frame="9" Value="0.921" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="30" Frame="12" Value="1.291" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="31" Frame="15" Value="0.933" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="32" Frame="19" Value="1" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="33" Frame="33" Value="0.945" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="34" Frame="36" Value="1.195" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="35" Frame="39" Value="0.953" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="36" Frame="43" Value="1" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
        </KeyframeIndex>
      </Object>
      <Object Type="Locator" Id="37" Name="Camera target" Visible="1" RotationMode="XYZ">
        <Color r="1" g="1" b="0"/>
        <CurrentTransformation><Vector3D x="-3" y="1.5" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <KeyframeIndex>
          <Channel Type="TRANSLATE_X" Extrapolation="CONSTANT">
            <Keyframe Id="38" Frame="0" Value="-3" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="39" Frame="48" Value="3" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
        </KeyframeIndex>
      </Object>
      <Object Type="Camera" Id="40" Name="Camera" Visible="1" RotationMode="XYZ" Target="37">
        <Color r="0.9063317533440594" g="0.9063317533440594" b="0.9063317533440594"/>
        <CurrentTransformation><Vector3D x="-2" y="3.5" z="12"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <Value Channel="LENS" Value="28"/>
        <KeyframeIndex>
          <Channel Type="TRANSLATE_X" Extrapolation="CONSTANT">
            <Keyframe Id="41" Frame="0" Value="-2" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="42" Frame="48" Value="2" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
        </KeyframeIndex>
      </Object>
    </ObjectIndex>
  </Scene>
</AnimationPlaygroundFile>
