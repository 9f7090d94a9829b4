<!--
  The "Variance Occlusion Volume" representation of image data. Every
  property is one parameter of vtkVarianceOcclusionVolumeMapper (see
  VariancePass/vtkVarianceOcclusionParameters.h): its name is "VarianceOcclusion"
  and the mapper's name, so that none collides with ParaView's own (it has
  an OcclusionStrength); its default, range and documentation are the C++
  ones. The array, component, transfer functions, isovalues, blend mode and
  lights are ParaView's, shared with the stock volume representation.
-->
<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <RepresentationProxy name="VarianceOcclusionVolumeRepresentation"
        class="vtkVarianceOcclusionVolumeRepresentation"
        processes="client|renderserver|dataserver"
        base_proxygroup="representations"
        base_proxyname="UniformGridVolumeRepresentation">
      <Documentation>
        ParaView's volume representation of image data drawn with
        vtkVarianceOcclusionVolumeMapper: ambient occlusion and hard or soft
        shadows from a variance occlusion map (Penner and Mitchell 2008), in
        the isosurface and the composite blend modes; the other blend modes
        render as VTK's GPU ray caster.
      </Documentation>
        <IntVectorProperty name="VarianceOcclusionAmbientOcclusion"
            label="Ambient Occlusion"
            command="SetVarianceOcclusionAmbientOcclusion"
            number_of_elements="1"
            default_values="1">
          <BooleanDomain name="bool" />
          <Documentation>Darken isosurfaces (isosurface blend mode) and samples (composite blend mode) by ambient occlusion from the variance occlusion map. Default: 1.</Documentation>
        </IntVectorProperty>

        <DoubleVectorProperty name="VarianceOcclusionOcclusionStrength"
            label="Occlusion Strength"
            command="SetVarianceOcclusionOcclusionStrength"
            number_of_elements="1"
            default_values="1">
          <DoubleRangeDomain name="range" min="0" max="1" />
          <Documentation>How much of the ambient and diffuse light full occlusion removes: A = 1 - strength x occlusion multiplies them; specular is left alone. 0 to 1. Default: 1.</Documentation>
        </DoubleVectorProperty>

        <IntVectorProperty name="VarianceOcclusionNumberOfOcclusionLevels"
            label="Occlusion Levels"
            command="SetVarianceOcclusionNumberOfOcclusionLevels"
            number_of_elements="1"
            default_values="4">
          <IntRangeDomain name="range" min="1" max="8" />
          <Documentation>Map levels sampled, from the finest (level L has a Gaussian footprint of sigma = 2^(L+1) voxels). 1 to 8. Default: 4.</Documentation>
        </IntVectorProperty>

        <IntVectorProperty name="VarianceOcclusionOcclusionSampling"
            label="Occlusion Sampling"
            command="SetVarianceOcclusionOcclusionSampling"
            number_of_elements="1"
            default_values="1">
          <EnumerationDomain name="enum">
            <Entry text="Normal" value="0" />
            <Entry text="Cones" value="1" />
          </EnumerationDomain>
          <Documentation>Where the levels are sampled: Cones tile the hemisphere around the normal (correlates best with ray-traced occlusion), Normal is the paper's one sample per level along the normal. Default: Cones.</Documentation>
        </IntVectorProperty>

        <IntVectorProperty name="VarianceOcclusionNumberOfOcclusionCones"
            label="Occlusion Cones"
            command="SetVarianceOcclusionNumberOfOcclusionCones"
            number_of_elements="1"
            default_values="6">
          <IntRangeDomain name="range" min="1" max="16" />
          <Documentation>Cones sampling: one cone around the normal and the others in a ring, equal solid angles. 1 to 16; more cones over-occlude concave corners less. Default: 6.</Documentation>
          <Hints>
            <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VarianceOcclusionOcclusionSampling" value="1" />
          </Hints>
        </IntVectorProperty>

        <IntVectorProperty name="VarianceOcclusionOcclusionEstimator"
            label="Occlusion Estimator"
            command="SetVarianceOcclusionOcclusionEstimator"
            number_of_elements="1"
            default_values="1">
          <EnumerationDomain name="enum">
            <Entry text="Chebyshev" value="0" />
            <Entry text="Four-Moment Upper" value="1" />
            <Entry text="Four-Moment Lower" value="2" />
            <Entry text="Four-Moment Midpoint" value="3" />
            <Entry text="Four-Moment Blend" value="4" />
          </EnumerationDomain>
          <Documentation>How a level's moments estimate the fraction of its neighbourhood above the threshold: Chebyshev (the paper's upper bound on two moments), the sharp four-moment upper or lower bound, their midpoint, or a blend of the two. Default: Four-Moment Upper.</Documentation>
        </IntVectorProperty>

        <DoubleVectorProperty name="VarianceOcclusionOcclusionEstimatorBlend"
            label="Estimator Blend"
            command="SetVarianceOcclusionOcclusionEstimatorBlend"
            number_of_elements="1"
            default_values="0.5" panel_visibility="advanced">
          <DoubleRangeDomain name="range" min="0" max="1" />
          <Documentation>Four-Moment Blend: the weight of the upper bound, from 0 (the lower bound) to 1 (the upper bound). Default: 0.5.</Documentation>
          <Hints>
            <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VarianceOcclusionOcclusionEstimator" value="4" />
          </Hints>
        </DoubleVectorProperty>

        <DoubleVectorProperty name="VarianceOcclusionOcclusionOffsetScale"
            label="Occlusion Offset Scale"
            command="SetVarianceOcclusionOcclusionOffsetScale"
            number_of_elements="1"
            default_values="2" panel_visibility="advanced">
          <DoubleRangeDomain name="range" min="0" max="16" />
          <Documentation>Normal sampling: distance of each level's sample from the surface along the normal, in units of the level's sigma. 0 to 16. Default: 2.</Documentation>
          <Hints>
            <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VarianceOcclusionOcclusionSampling" value="0" />
          </Hints>
        </DoubleVectorProperty>

        <IntVectorProperty name="VarianceOcclusionOcclusionCombineMode"
            label="Occlusion Combine Mode"
            command="SetVarianceOcclusionOcclusionCombineMode"
            number_of_elements="1"
            default_values="0" panel_visibility="advanced">
          <EnumerationDomain name="enum">
            <Entry text="Maximum" value="0" />
            <Entry text="Average" value="1" />
          </EnumerationDomain>
          <Documentation>Normal sampling: how the levels' occlusions combine, the maximum (the paper's) or the average. Default: Maximum.</Documentation>
          <Hints>
            <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VarianceOcclusionOcclusionSampling" value="0" />
          </Hints>
        </IntVectorProperty>

        <IntVectorProperty name="VarianceOcclusionOcclusionThresholdMode"
            label="Occlusion Threshold"
            command="SetVarianceOcclusionOcclusionThresholdMode"
            number_of_elements="1"
            default_values="0" panel_visibility="advanced">
          <EnumerationDomain name="enum">
            <Entry text="Half Voxel Below" value="0" />
            <Entry text="Isovalue" value="1" />
            <Entry text="Fixed Value" value="2" />
          </EnumerationDomain>
          <Documentation>The value a voxel must exceed to occlude: the value half a voxel under the surface along the normal (the paper's), the isovalue, or the fixed Occlusion Threshold Value. Default: Half Voxel Below.</Documentation>
        </IntVectorProperty>

        <DoubleVectorProperty name="VarianceOcclusionOcclusionThresholdValue"
            label="Occlusion Threshold Value"
            command="SetVarianceOcclusionOcclusionThresholdValue"
            number_of_elements="1"
            default_values="0" panel_visibility="advanced">
          <Documentation>Fixed Value threshold: the occluding value, in data units. Default: 0.</Documentation>
          <Hints>
            <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VarianceOcclusionOcclusionThresholdMode" value="2" />
          </Hints>
        </DoubleVectorProperty>

        <IntVectorProperty name="VarianceOcclusionViewDependentOcclusion"
            label="View-Dependent Occlusion"
            command="SetVarianceOcclusionViewDependentOcclusion"
            number_of_elements="1"
            default_values="0" panel_visibility="advanced">
          <BooleanDomain name="bool" />
          <Documentation>Normal sampling: sample along the normal averaged with the view vector (the paper's view-dependent occlusion). Default: 0.</Documentation>
          <Hints>
            <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VarianceOcclusionOcclusionSampling" value="0" />
          </Hints>
        </IntVectorProperty>

        <DoubleVectorProperty name="VarianceOcclusionMinimumVariance"
            label="Minimum Variance"
            command="SetVarianceOcclusionMinimumVariance"
            number_of_elements="1"
            default_values="1e-06" panel_visibility="advanced">
          <DoubleRangeDomain name="range" min="0" />
          <Documentation>The smallest variance Chebyshev's bound uses, in normalised map units squared. Default: 1e-06.</Documentation>
        </DoubleVectorProperty>

        <IntVectorProperty name="VarianceOcclusionNumberOfRefinementSteps"
            label="Refinement Steps"
            command="SetVarianceOcclusionNumberOfRefinementSteps"
            number_of_elements="1"
            default_values="8" panel_visibility="advanced">
          <IntRangeDomain name="range" min="0" max="32" />
          <Documentation>Bisection steps that refine each isosurface hit between the samples around the crossing; 0 keeps VTK's own hit. 0 to 32. Default: 8.</Documentation>
        </IntVectorProperty>

        <IntVectorProperty name="VarianceOcclusionShadowMode"
            label="Shadows"
            command="SetVarianceOcclusionShadowMode"
            number_of_elements="1"
            default_values="0">
          <EnumerationDomain name="enum">
            <Entry text="None" value="0" />
            <Entry text="Hard" value="1" />
            <Entry text="Soft" value="2" />
          </EnumerationDomain>
          <Documentation>Shadows toward each light of the view: none, hard (a ray any isosurface crossing blocks) or soft (the map's estimate along one ray, at a level rising with the distance, as an area light's penumbra grows). Default: None.</Documentation>
        </IntVectorProperty>

        <DoubleVectorProperty name="VarianceOcclusionShadowStrength"
            label="Shadow Strength"
            command="SetVarianceOcclusionShadowStrength"
            number_of_elements="1"
            default_values="1">
          <DoubleRangeDomain name="range" min="0" max="1" />
          <Documentation>How much light a full shadow removes. 0 to 1. Default: 1.</Documentation>
          <Hints>
            <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VarianceOcclusionShadowMode" value="0" inverse="1" />
          </Hints>
        </DoubleVectorProperty>

        <DoubleVectorProperty name="VarianceOcclusionShadowLightSize"
            label="Shadow Light Size"
            command="SetVarianceOcclusionShadowLightSize"
            number_of_elements="1"
            default_values="0.1">
          <DoubleRangeDomain name="range" min="0" max="2" />
          <Documentation>Soft shadows: the size of the light, the ratio of the penumbra's width to the distance from the occluder. 0 to 2. Default: 0.1.</Documentation>
          <Hints>
            <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VarianceOcclusionShadowMode" value="2" />
          </Hints>
        </DoubleVectorProperty>

        <DoubleVectorProperty name="VarianceOcclusionShadowStepLength"
            label="Shadow Step Length"
            command="SetVarianceOcclusionShadowStepLength"
            number_of_elements="1"
            default_values="0" panel_visibility="advanced">
          <DoubleRangeDomain name="range" min="0" />
          <Documentation>Step of the shadow rays in world units; 0 picks half the smallest spacing for hard shadows and the finest level's sigma for soft ones. A soft ray's step widens to the penumbra's footprint (the light size times the distance travelled) where that is wider. Default: 0.</Documentation>
          <Hints>
            <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VarianceOcclusionShadowMode" value="0" inverse="1" />
          </Hints>
        </DoubleVectorProperty>

        <DoubleVectorProperty name="VarianceOcclusionShadowMaximumDistance"
            label="Shadow Maximum Distance"
            command="SetVarianceOcclusionShadowMaximumDistance"
            number_of_elements="1"
            default_values="0" panel_visibility="advanced">
          <DoubleRangeDomain name="range" min="0" />
          <Documentation>Longest shadow ray in world units; 0 marches until the ray leaves the volume or reaches a positional light. Default: 0.</Documentation>
          <Hints>
            <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VarianceOcclusionShadowMode" value="0" inverse="1" />
          </Hints>
        </DoubleVectorProperty>

        <IntVectorProperty name="VarianceOcclusionCutAwayMaterialOccludes"
            label="Cut-Away Material Occludes"
            command="SetVarianceOcclusionCutAwayMaterialOccludes"
            number_of_elements="1"
            default_values="0" panel_visibility="advanced">
          <BooleanDomain name="bool" />
          <Documentation>Whether material that cropping or clipping removes still occludes and casts shadows. Default: 0.</Documentation>
        </IntVectorProperty>

        <IntVectorProperty name="VarianceOcclusionOutputMode"
            label="Output"
            command="SetVarianceOcclusionOutputMode"
            number_of_elements="1"
            default_values="0" panel_visibility="advanced">
          <EnumerationDomain name="enum">
            <Entry text="Shaded" value="0" />
            <Entry text="Occlusion Only" value="1" />
            <Entry text="Shadow Only" value="2" />
          </EnumerationDomain>
          <Documentation>What is drawn: the shaded surface, or for tuning and tests the occlusion only (grey = 1 - occlusion) or the shadows only (grey = the lights' mean visibility). Default: Shaded.</Documentation>
        </IntVectorProperty>

        <IntVectorProperty name="VarianceOcclusionMapBuildMode"
            label="Map Build"
            command="SetVarianceOcclusionMapBuildMode"
            number_of_elements="1"
            default_values="0" panel_visibility="advanced">
          <EnumerationDomain name="enum">
            <Entry text="Automatic" value="0" />
            <Entry text="CPU" value="1" />
            <Entry text="GPU" value="2" />
          </EnumerationDomain>
          <Documentation>Where the occlusion map is built: Automatic (the GPU where the levels fit, except on software OpenGL such as llvmpipe), the CPU or the GPU. Default: Automatic.</Documentation>
        </IntVectorProperty>

        <IntVectorProperty name="VarianceOcclusionPrecomputeCompositeOcclusion"
            label="Precompute Composite Occlusion"
            command="SetVarianceOcclusionPrecomputeCompositeOcclusion"
            number_of_elements="1"
            default_values="1" panel_visibility="advanced">
          <BooleanDomain name="bool" />
          <Documentation>Composite blend mode: read the occlusion from a volume precomputed on the map's finest lattice (rebuilt when the map, the threshold or the occlusion parameters change) instead of estimating it at every sample. Default: on.</Documentation>
        </IntVectorProperty>

        <IntVectorProperty name="VarianceOcclusionPrecomputeCompositeShadows"
            label="Precompute Composite Shadows"
            command="SetVarianceOcclusionPrecomputeCompositeShadows"
            number_of_elements="1"
            default_values="1" panel_visibility="advanced">
          <BooleanDomain name="bool" />
          <Documentation>Composite blend mode, soft shadows: read each light's shadow from a light volume (rebuilt when a light moves against the data) instead of marching toward it from every sample. Default: on.</Documentation>
        </IntVectorProperty>

        <IntVectorProperty name="VarianceOcclusionCompositeLightVolumeLevel"
            label="Composite Light Volume Level"
            command="SetVarianceOcclusionCompositeLightVolumeLevel"
            number_of_elements="1"
            default_values="1" panel_visibility="advanced">
          <IntRangeDomain name="range" min="0" max="1" />
          <Documentation>Composite blend mode, precomputed soft shadows: the map level whose lattice the light volumes are built on, 0 (the finest) or 1 (twice as coarse along each axis: a rebuild, on every camera move for camera lights, marches an eighth as many voxels). Default: 1.</Documentation>
        </IntVectorProperty>

        <IntVectorProperty name="VarianceOcclusionCompositeDimLightVolumeLevel"
            label="Composite Dim Light Volume Level"
            command="SetVarianceOcclusionCompositeDimLightVolumeLevel"
            number_of_elements="1"
            default_values="2" panel_visibility="advanced">
          <IntRangeDomain name="range" min="0" max="2" />
          <Documentation>Composite blend mode, precomputed soft shadows: the map level whose lattice the light volumes of dim lights are built on, 0 to 2. A light is dim under half the brightest light's luminance, as the light kit's fill, back and head lights are; its shadow weighs as little in the lit color, and its rebuild on a camera move marches an eighth as many voxels per level. Default: 2.</Documentation>
        </IntVectorProperty>

        <IntVectorProperty name="VarianceOcclusionCompositeOcclusionModel"
            label="Composite Occlusion Model"
            command="SetVarianceOcclusionCompositeOcclusionModel"
            number_of_elements="1"
            default_values="0">
          <EnumerationDomain name="enum">
            <Entry text="Scalar Moments" value="0" />
            <Entry text="Opacity Map" value="1" />
          </EnumerationDomain>
          <Documentation>Composite blend mode: where the occlusion of each sample comes from: Scalar Moments (the paper's: the map of the scalars, material above a threshold occludes as if opaque; no map rebuild when the transfer function changes) or Opacity Map (a map of the scalar opacity transfer function applied to the scalars: follows translucent material, rebuilt when the opacity function changes). Default: Scalar Moments.</Documentation>
        </IntVectorProperty>

        <IntVectorProperty name="VarianceOcclusionCompositeThresholdMode"
            label="Composite Threshold"
            command="SetVarianceOcclusionCompositeThresholdMode"
            number_of_elements="1"
            default_values="0" panel_visibility="advanced">
          <EnumerationDomain name="enum">
            <Entry text="Opacity Level" value="0" />
            <Entry text="Sample Value" value="1" />
          </EnumerationDomain>
          <Documentation>Composite blend mode, Scalar Moments: the value above which material occludes: Opacity Level (the lowest scalar whose scalar opacity exceeds Composite Opacity Level times the transfer function's largest opacity; where none does nothing occludes) or Sample Value (the sample's own value: only denser material occludes it). Default: Opacity Level.</Documentation>
          <Hints>
            <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VarianceOcclusionCompositeOcclusionModel" value="0" />
          </Hints>
        </IntVectorProperty>

        <DoubleVectorProperty name="VarianceOcclusionCompositeOpacityLevel"
            label="Composite Opacity Level"
            command="SetVarianceOcclusionCompositeOpacityLevel"
            number_of_elements="1"
            default_values="0.5" panel_visibility="advanced">
          <DoubleRangeDomain name="range" min="0" max="1" />
          <Documentation>Composite blend mode, Opacity Level threshold: the fraction, 0 to 1, of the transfer function's largest scalar opacity looked for in it (at one half, material at least half as opaque as the densest occludes). Default: 0.5.</Documentation>
          <Hints>
            <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="VarianceOcclusionCompositeThresholdMode" value="0" />
          </Hints>
        </DoubleVectorProperty>

        <IntVectorProperty name="VarianceOcclusionOpacityWeightedShadows"
            label="Opacity-Weighted Shadows"
            command="SetVarianceOcclusionOpacityWeightedShadows"
            number_of_elements="1"
            default_values="1" panel_visibility="advanced">
          <BooleanDomain name="bool" />
          <Documentation>Composite blend mode: scale a sample's shadow by its own scalar opacity (before VTK's correction for the sample distance), as the paper found useful: translucent context is darkened less than what it surrounds. Default: 1.</Documentation>
        </IntVectorProperty>

        <IntVectorProperty name="VarianceOcclusionCompositeLayerEntryOcclusion"
            label="Layer Entry Occlusion"
            command="SetVarianceOcclusionCompositeLayerEntryOcclusion"
            number_of_elements="1"
            default_values="1" panel_visibility="advanced">
          <BooleanDomain name="bool" />
          <Documentation>Composite blend mode: a sample inside a layer (a run of occluding material, at or above the opacity level's threshold, or of translucent material under it) takes the occlusion and shadows of the layer's first sample along its ray, where the viewer meets the layer's surface, instead of its own, so that open surfaces are not darkened by the material under them. A layer goes on across the data's pieces (MPI ranks), and across depth peels in a serial render. Default: 1.</Documentation>
        </IntVectorProperty>

    </RepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <Documentation>
        Adds "Variance Occlusion Volume" to the representations of image
        data. Its properties shared with the stock volume representation
        (array, transfer functions, blend mode, isovalues, shading,
        cropping) are linked to it, as ParaView's NVIDIA IndeX plugin does.
      </Documentation>
      <RepresentationType subproxy="VarianceOcclusionVolumeRepresentation"
          text="Variance Occlusion Volume" />
      <SubProxy>
        <Proxy name="VarianceOcclusionVolumeRepresentation"
            proxygroup="representations"
            proxyname="VarianceOcclusionVolumeRepresentation" />
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input" />
          <Exception name="Visibility" />
          <Exception name="Representation" />
        </ShareProperties>
        <ExposedProperties>
          <!-- Each group shows only while this representation is selected.
               ParaView shows its own volume rendering group for "Volume"
               alone: the properties of it that this representation uses
               (shared with the stock representation) are exposed again. -->
          <PropertyGroup label="Variance Occlusion: Volume Rendering">
            <Property name="Shade" exposed_name="VarianceOcclusionShade" />
            <Property name="BlendMode" exposed_name="VarianceOcclusionBlendMode" />
            <Property name="IsosurfaceValues" exposed_name="VarianceOcclusionIsosurfaceValues" />
            <!-- The plane is this representation's own: ParaView initialises
                 the plane of an exposed property only, and sharing copies no
                 proxy property (without it the slice shader did not compile). -->
            <Property name="SliceFunction" exposed_name="VarianceOcclusionSliceFunction" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                  property="Representation" value="Variance Occlusion Volume" />
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Variance Occlusion: Ambient Occlusion">
            <Property name="VarianceOcclusionAmbientOcclusion" />
            <Property name="VarianceOcclusionOcclusionStrength" />
            <Property name="VarianceOcclusionNumberOfOcclusionLevels" />
            <Property name="VarianceOcclusionOcclusionSampling" />
            <Property name="VarianceOcclusionNumberOfOcclusionCones" />
            <Property name="VarianceOcclusionOcclusionEstimator" />
            <Property name="VarianceOcclusionOcclusionEstimatorBlend" />
            <Property name="VarianceOcclusionOcclusionOffsetScale" />
            <Property name="VarianceOcclusionOcclusionCombineMode" />
            <Property name="VarianceOcclusionOcclusionThresholdMode" />
            <Property name="VarianceOcclusionOcclusionThresholdValue" />
            <Property name="VarianceOcclusionViewDependentOcclusion" />
            <Property name="VarianceOcclusionMinimumVariance" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                  property="Representation" value="Variance Occlusion Volume" />
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Variance Occlusion: Shadows">
            <Property name="VarianceOcclusionShadowMode" />
            <Property name="VarianceOcclusionShadowStrength" />
            <Property name="VarianceOcclusionShadowLightSize" />
            <Property name="VarianceOcclusionShadowStepLength" />
            <Property name="VarianceOcclusionShadowMaximumDistance" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                  property="Representation" value="Variance Occlusion Volume" />
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Variance Occlusion: Composite Blend Mode">
            <Property name="VarianceOcclusionCompositeOcclusionModel" />
            <Property name="VarianceOcclusionCompositeThresholdMode" />
            <Property name="VarianceOcclusionCompositeOpacityLevel" />
            <Property name="VarianceOcclusionOpacityWeightedShadows" />
            <Property name="VarianceOcclusionCompositeLayerEntryOcclusion" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                  property="Representation" value="Variance Occlusion Volume" />
            </Hints>
          </PropertyGroup>
          <PropertyGroup label="Variance Occlusion: Surfaces, Cuts and Map">
            <Property name="VarianceOcclusionNumberOfRefinementSteps" />
            <Property name="VarianceOcclusionCutAwayMaterialOccludes" />
            <Property name="VarianceOcclusionOutputMode" />
            <Property name="VarianceOcclusionMapBuildMode" />
            <Property name="VarianceOcclusionPrecomputeCompositeOcclusion" />
            <Property name="VarianceOcclusionPrecomputeCompositeShadows" />
            <Property name="VarianceOcclusionCompositeLightVolumeLevel" />
            <Property name="VarianceOcclusionCompositeDimLightVolumeLevel" />
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                  property="Representation" value="Variance Occlusion Volume" />
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
