<ServerManagerConfiguration>
  <!-- File › Save Data › *.vdb (only in builds with OpenVDB). A PWriterProxy: ParaView offers it in
       parallel sessions; vtkPParticleVDBWriter gathers the pieces and rank 0 writes one file. -->
  <ProxyGroup name="writers">
    <PWriterProxy name="ParticleVDBWriter" class="vtkPParticleVDBWriter"
      label="ParticleAO OpenVDB">
      <Documentation short_help="Sparse OpenVDB fog volumes, one grid per pyramid level.">
        Writes an image, or the Particle Voxelizer's pyramid (its Pyramid port), as OpenVDB
        FloatGrids ("density", "density_L1", ...), only voxels above the background active,
        index (i,j,k) at the image's point (i,j,k). Written to a temporary file and renamed.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <DataTypeDomain name="input_type" composite_data_supported="1">
          <DataType value="vtkImageData"/>
          <DataType value="vtkMultiBlockDataSet"/>
        </DataTypeDomain>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <Documentation>The .vdb file to write.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="HalfFloat" command="SetHalfFloat" number_of_elements="1"
        default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Store 16-bit floats.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="BackgroundTolerance" command="SetBackgroundTolerance"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Voxels with |value| at or below this stay inactive.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <WriterFactory extensions="vdb" file_description="ParticleAO OpenVDB"/>
      </Hints>
    </PWriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
