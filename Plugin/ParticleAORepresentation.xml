<ServerManagerConfiguration>
  <!-- The "Particle AO" representation of the render view: ParaView's Surface representation
       drawn by vtkParticleAOMapper (sphere impostors with ambient occlusion). Its own
       properties are exposed on GeometryRepresentation and UnstructuredGridRepresentation (the
       Extensions below); all the Surface properties (colouring, opacity, lighting...) are shared
       with the Surface representation. -->
  <ProxyGroup name="representations">
    <RepresentationProxy name="ParticleAORepresentation" class="vtkParticleAORepresentation"
      processes="client|renderserver|dataserver"
      base_proxygroup="representations" base_proxyname="SurfaceRepresentation">
      <Documentation short_help="Particles as spheres with ambient occlusion.">
        Draws every point of a vertex cell as a sphere (radius from a point array, else the
        constant Particle Radius) with ambient occlusion: None, Cone Traced (voxel cone tracing
        on a density pyramid built on the GPU) or Ray Cast (progressive, exact ray-sphere tests).
        Composite data are drawn as one set of particles; level of detail is not used.
      </Documentation>
      <IntVectorProperty name="AOMode" label="AO Mode" command="SetAOMode"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="Cone Traced"/>
          <Entry value="2" text="Ray Cast"/>
        </EnumerationDomain>
        <Documentation>How ambient occlusion is computed. None draws shaded spheres only. Cone
          Traced traces Number Of Cones cones through a voxelized density of the particles
          (fast, approximate). Ray Cast adds Rays Per Frame cosine-weighted rays per pixel at
          each render, up to Total Rays, while the view stays the same (the reference).</Documentation>
      </IntVectorProperty>
      <!-- attribute_type: the array picked by default when there is no "radius" array is the
           domain's first entry, the none string, rather than the data's active scalars
           (particles have no rational weights). -->
      <StringVectorProperty name="RadiusArray" label="Radius Array" command="SelectRadiusArray"
        number_of_elements="5" element_types="0 0 0 0 2" default_values="0;0;0;0;radius" default_values_delimiter=";">
        <ArrayListDomain name="array_list" attribute_type="RationalWeights"
          input_domain_name="input_array_point_1" none_string="(constant radius)">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Point array with each particle's radius (default "radius"). Without one,
          every particle has the constant Particle Radius.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="ParticleRadius" label="Particle Radius"
        command="SetParticleRadius" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Radius of every particle when there is no radius array.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AORadius" label="AO Radius" command="SetAORadius"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Only spheres within this distance of a surface point occlude it, in the
          data's units. 0 = 4 times the largest particle radius.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfCones" label="Number Of Cones" command="SetNumberOfCones"
        number_of_elements="1" default_values="9">
        <IntRangeDomain name="range" min="1" max="32"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AOMode"
            value="1"/>
        </Hints>
        <Documentation>Cone Traced: cones tiling the hemisphere above each surface point.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConeAperture" label="Cone Aperture" command="SetConeAperture"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="160"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AOMode"
            value="1"/>
        </Hints>
        <Documentation>Cone Traced: each cone's full opening angle in degrees. 0 = automatic
          (cones of equal solid angle).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NearFieldRays" label="Near Field Rays" command="SetNearFieldRays"
        number_of_elements="1" default_values="32" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="32"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AOMode"
            value="1"/>
        </Hints>
        <Documentation>Cone Traced: rays traced exactly against the spheres near each surface
          point, before the cones take over (0 = cones only: faster, less exact; see
          vtkParticleAOMapper::SetNearFieldRays).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SurfaceCacheResolution" label="Surface Cache Resolution"
        command="SetSurfaceCacheResolution" number_of_elements="1" default_values="32"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="128"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AOMode"
            value="1"/>
        </Hints>
        <Documentation>Cone Traced: texels per sphere edge of the cache that keeps A over every
          sphere's surface while the camera turns (0 = no cache: faster when every frame is a new
          time step; see vtkParticleAOMapper::SetSurfaceCacheResolution).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SurfaceCacheInteractiveTexels"
        label="Surface Cache Interactive Texels" command="SetSurfaceCacheInteractiveTexels"
        number_of_elements="1" default_values="16384" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AOMode"
            value="1"/>
        </Hints>
        <Documentation>Cone Traced: the most cache texels one interactive render (while the
          camera is dragged) estimates; pixels whose texels wait read a coarser map, and the
          still render that ends the interaction completes them (0 = no limit; see
          vtkParticleAOMapper::SetSurfaceCacheInteractiveTexels).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SurfaceCacheMemory" label="Surface Cache Memory (MiB)"
        command="SetSurfaceCacheMemory" number_of_elements="1" default_values="256"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AOMode"
            value="1"/>
        </Hints>
        <Documentation>Cone Traced: the most GPU memory the surface cache's tiles may take, in
          MiB. Where the data's spheres need more, only those that views show large enough on
          screen get a tile; a view that needs more is drawn without the cache (see
          vtkParticleAOMapper::SetSurfaceCacheMaxMemoryInBytes).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="NearFieldLength" label="Near Field Length"
        command="SetNearFieldLength" number_of_elements="1" default_values="2.5"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AOMode"
            value="1"/>
        </Hints>
        <Documentation>Cone Traced: how far the near field's rays reach, in units of the largest
          particle radius (at most AO Radius).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConeLevelBias" label="Cone Level Bias"
        command="SetConeLevelBias" number_of_elements="1" default_values="0"
        panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="4"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AOMode"
            value="1"/>
        </Hints>
        <Documentation>Cone Traced: how many pyramid levels finer than a cone's footprint each
          sample reads. 1 to 2 keep thin closed layers (shells, membranes) opaque to the cones;
          0 is slightly more accurate on compact molecules.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ConePyramid" label="Cone Pyramid" command="SetConePyramid"
        number_of_elements="1" default_values="2" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Mean Density"/>
          <Entry value="1" text="Directional Opacity"/>
          <Entry value="2" text="Automatic"/>
        </EnumerationDomain>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AOMode"
            value="1"/>
        </Hints>
        <Documentation>Cone Traced: what the cones read beyond the near field. Mean Density: the
          mean density of each coarse voxel. Directional Opacity: each coarse voxel's opacity
          when crossed along x, y or z, which keeps thin closed layers (shells, membranes) and
          loose granular packings opaque to the cones, but darkens compact molecules. Automatic
          (default): Directional Opacity when the spheres hardly overlap (a granular packing),
          else Mean Density (molecules).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="VoxelResolution" label="Voxel Resolution"
        command="SetVoxelResolution" number_of_elements="1" default_values="64"
        panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="2048"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AOMode"
            value="1"/>
        </Hints>
        <Documentation>Cone Traced: voxels along the longest edge of the particles' bounds.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="RaysPerFrame" label="Rays Per Frame" command="SetRaysPerFrame"
        number_of_elements="1" default_values="4" panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="1024"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AOMode"
            value="2"/>
        </Hints>
        <Documentation>Ray Cast: rays per pixel added at each render.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="TotalRays" label="Total Rays" command="SetTotalRays"
        number_of_elements="1" default_values="256">
        <IntRangeDomain name="range" min="1"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AOMode"
            value="2"/>
        </Hints>
        <Documentation>Ray Cast: rays per pixel after which renders stop adding rays (until the
          camera, the data or a setting changes).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="AOOnly" label="AO Only" command="SetAOOnly"
        number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Draw the accessibility itself as grey (white = open, black = fully
          occluded) instead of the shaded colour times the accessibility.</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <Extension name="GeometryRepresentation">
      <Documentation>Adds the "Particle AO" representation.</Documentation>
      <RepresentationType subproxy="ParticleAORepresentation" text="Particle AO" subtype="Surface"/>
      <SubProxy>
        <Proxy name="ParticleAORepresentation" proxygroup="representations"
          proxyname="ParticleAORepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Particle AO">
            <Property name="AOMode"/>
            <Property name="RadiusArray"/>
            <Property name="ParticleRadius"/>
            <Property name="AORadius"/>
            <Property name="NumberOfCones"/>
            <Property name="ConeAperture" panel_visibility="advanced"/>
            <Property name="ConeLevelBias" panel_visibility="advanced"/>
            <Property name="ConePyramid" panel_visibility="advanced"/>
            <Property name="NearFieldRays" panel_visibility="advanced"/>
            <Property name="NearFieldLength" panel_visibility="advanced"/>
            <Property name="SurfaceCacheResolution" panel_visibility="advanced"/>
            <Property name="SurfaceCacheInteractiveTexels" panel_visibility="advanced"/>
            <Property name="SurfaceCacheMemory" panel_visibility="advanced"/>
            <Property name="VoxelResolution" panel_visibility="advanced"/>
            <Property name="RaysPerFrame" panel_visibility="advanced"/>
            <Property name="TotalRays"/>
            <Property name="AOOnly"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="Representation" value="Particle AO"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>

    <Extension name="UnstructuredGridRepresentation">
      <Documentation>Adds the "Particle AO" representation.</Documentation>
      <RepresentationType subproxy="ParticleAORepresentation" text="Particle AO" subtype="Surface"/>
      <SubProxy>
        <Proxy name="ParticleAORepresentation" proxygroup="representations"
          proxyname="ParticleAORepresentation"/>
        <ShareProperties subproxy="SurfaceRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Particle AO">
            <Property name="AOMode"/>
            <Property name="RadiusArray"/>
            <Property name="ParticleRadius"/>
            <Property name="AORadius"/>
            <Property name="NumberOfCones"/>
            <Property name="ConeAperture" panel_visibility="advanced"/>
            <Property name="ConeLevelBias" panel_visibility="advanced"/>
            <Property name="ConePyramid" panel_visibility="advanced"/>
            <Property name="NearFieldRays" panel_visibility="advanced"/>
            <Property name="NearFieldLength" panel_visibility="advanced"/>
            <Property name="VoxelResolution" panel_visibility="advanced"/>
            <Property name="RaysPerFrame" panel_visibility="advanced"/>
            <Property name="TotalRays"/>
            <Property name="AOOnly"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                property="Representation" value="Particle AO"/>
            </Hints>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
