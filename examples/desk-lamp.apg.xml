<?xml version="1.0" encoding="UTF-8"?>
<AnimationPlaygroundFile Version="7">
  <Scene>
    <Time FrameStart="0" FrameEnd="96" FrameCurrent="0" FramesPerSecond="24"/>
    <Render Width="1280" Height="720" Camera="23" Antialias="1" Shadows="1" Helpers="0"><Background r="0.16470588235294117" g="0.17647058823529413" b="0.2"/></Render>
    <ObjectIndex>
      <Object Type="Plane" Id="1" Name="Desk" Visible="1" RotationMode="XYZ">
        <Color r="0.6262096812245096" g="0.5063864292846207" b="0.3810918585155354"/>
        <CurrentTransformation><Vector3D x="0" y="0" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="10" y="1" z="10"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <KeyframeIndex>
        </KeyframeIndex>
      </Object>
      <Object Type="Cube" Id="2" Name="Base" Visible="1" RotationMode="XYZ">
        <Color r="0.8808250210902997" g="0.8808250210902997" b="0.8962438838245138"/>
        <CurrentTransformation><Vector3D x="0" y="0.08" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1.2" y="0.16" z="1.2"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <KeyframeIndex>
        </KeyframeIndex>
      </Object>
      <Object Type="Cube" Id="3" Name="Lower arm" Visible="1" RotationMode="ZXY" Parent="2">
        <Color r="0.8808250210902997" g="0.8808250210902997" b="0.8962438838245138"/>
        <CurrentTransformation><Vector3D x="0" y="0.66" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="0.12" y="1.6" z="0.12"/></CurrentScale>
        <Pivot><Vector3D x="0" y="-0.5" z="0"/></Pivot>
        <ParentInverse m="0.8333333333333334 0 0 0 0 6.25 0 0 0 0 0.8333333333333334 0 0 -0.5 0 1"/>
        <KeyframeIndex>
          <Channel Type="ROTATE_Y" Extrapolation="CONSTANT">
            <Keyframe Id="7" Frame="0" Value="0" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="8" Frame="48" Value="120" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="9" Frame="96" Value="0" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
          <Channel Type="ROTATE_Z" Extrapolation="CONSTANT">
            <Keyframe Id="10" Frame="0" Value="15" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="11" Frame="48" Value="-25" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="12" Frame="96" Value="15" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
        </KeyframeIndex>
      </Object>
      <Object Type="Cube" Id="4" Name="Upper arm" Visible="1" RotationMode="XYZ" Parent="3">
        <Color r="0.8808250210902997" g="0.8808250210902997" b="0.8962438838245138"/>
        <CurrentTransformation><Vector3D x="0" y="2.26" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="0.1" y="1.4" z="0.1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="-0.5" z="0"/></Pivot>
        <ParentInverse m="8.333333333333334 0 0 0 0 0.625 0 0 0 0 8.333333333333334 0 0 -0.6000000000000001 0 1"/>
        <KeyframeIndex>
          <Channel Type="ROTATE_Z" Extrapolation="CONSTANT">
            <Keyframe Id="13" Frame="0" Value="-70" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="14" Frame="24" Value="-30" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="15" Frame="48" Value="40" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="16" Frame="72" Value="-10" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="17" Frame="96" Value="-70" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
        </KeyframeIndex>
      </Object>
      <Object Type="Sphere" Id="5" Name="Shade" Visible="1" RotationMode="XYZ" Parent="4">
        <Color r="0.9063317533440594" g="0.3810918585155354" b="0.3491902126282938"/>
        <CurrentTransformation><Vector3D x="0" y="3.16" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="0.5" y="0.35" z="0.5"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <ParentInverse m="9.999999999999996 0 0 0 0 0.7142857142857142 0 0 0 0 9.999999999999996 0 0 -1.757142857142857 0 1"/>
        <KeyframeIndex>
          <Channel Type="ROTATE_Z" Extrapolation="CONSTANT">
            <Keyframe Id="18" Frame="0" Value="40" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="19" Frame="48" Value="-30" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
            <Keyframe Id="20" Frame="96" Value="40" Handle="AUTO_CLAMPED" Interpolation="BEZIER"/>
          </Channel>
        </KeyframeIndex>
      </Object>
      <Object Type="SpotLight" Id="6" Name="Bulb" Visible="1" RotationMode="XYZ" Parent="5">
        <Color r="1" g="0.9" b="0.7"/>
        <CurrentTransformation><Vector3D x="0" y="3" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="-90" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <ParentInverse m="2 0 0 0 0 2.8571428571428577 0 0 0 0 2 0 0 -9.02857142857143 0 1"/>
        <Value Channel="INTENSITY" Value="60"/>
        <Value Channel="SPOT_SIZE" Value="60"/>
        <KeyframeIndex>
        </KeyframeIndex>
      </Object>
      <Object Type="PointLight" Id="21" Name="Room" Visible="1" RotationMode="XYZ">
        <Color r="1" g="1" b="1"/>
        <CurrentTransformation><Vector3D x="-4" y="5" z="5"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <KeyframeIndex>
        </KeyframeIndex>
      </Object>
      <Object Type="Locator" Id="22" Name="Look here" Visible="1" RotationMode="XYZ">
        <Color r="1" g="1" b="0"/>
        <CurrentTransformation><Vector3D x="0" y="1.5" z="0"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <KeyframeIndex>
        </KeyframeIndex>
      </Object>
      <Object Type="Camera" Id="23" Name="Camera" Visible="1" RotationMode="XYZ" Target="22">
        <Color r="0.9063317533440594" g="0.9063317533440594" b="0.9063317533440594"/>
        <CurrentTransformation><Vector3D x="4" y="3.2" z="6.5"/></CurrentTransformation>
        <CurrentRotation><Vector3D x="0" y="0" z="0"/></CurrentRotation>
        <CurrentScale><Vector3D x="1" y="1" z="1"/></CurrentScale>
        <Pivot><Vector3D x="0" y="0" z="0"/></Pivot>
        <Value Channel="LENS" Value="35"/>
        <KeyframeIndex>
        </KeyframeIndex>
      </Object>
    </ObjectIndex>
  </Scene>
</AnimationPlaygroundFile>
