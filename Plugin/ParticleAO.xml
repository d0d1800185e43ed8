<ServerManagerConfiguration>
  <!-- ParticleAO's readers and filters. The writer is in ParticleAOWriters.xml (only when
       OpenVDB is found); the "Particle AO" representation in ParticleAORepresentation.xml. -->
  <ProxyGroup name="sources">
    <!-- Particle readers: File > Open by extension. Each makes points with one vertex
         each and a "radius" array. -->
    <SourceProxy name="ParticlePDBReader" class="vtkParticlePDBReader" label="ParticleAO PDB Reader">
      <Documentation short_help="Reads PDB (ParticleAO: all atoms, van der Waals radii) files as particles.">Points with one vertex each, point array "radius" (from the file, else Bondi van der Waals radii by element) and the file's other columns. A bad file gives an error with its line number.</Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The file to read.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="pdb ent" file_description="PDB (ParticleAO: all atoms, van der Waals radii)"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="ParticleMMCIFReader" class="vtkParticleMMCIFReader" label="ParticleAO mmCIF Reader">
      <Documentation short_help="Reads PDBx/mmCIF files (through gemmi) as particles.">Points with one vertex each, point array "radius" (Bondi van der Waals radii by element) and the atom sites' columns, as the PDB reader. Several models are time steps 0, 1, ... Gzipped files (.gz) are read too.</Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The file to read.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="cif pdbx mmcif cif.gz pdbx.gz mmcif.gz" file_description="PDBx/mmCIF (ParticleAO, gemmi)"/>
      </Hints>
    </SourceProxy>
    <!-- particleao.TrajectoryReader, a Python algorithm (MDAnalysis), written out here because
         Debian 12's paraview.util.vtkAlgorithm decorators fail on Python 3.11 (inspect.getargspec
         is gone). ParaView's Python must import particleao (PYTHONPATH, or the installed package). -->
    <SourceProxy name="ParticleTrajectoryReader" class="particleao.trajectory.TrajectoryReader"
      si_class="vtkSIPythonSourceProxy" label="ParticleAO Trajectory Reader">
      <Documentation short_help="Reads a topology + trajectory pair (GRO/TPR/PSF/PDB + XTC/TRR/DCD/NetCDF) through MDAnalysis.">Points in Å with one vertex each, point arrays "radius" (Bondi van der Waals radii by element), "element", "id", "residue", "atom_name", "residue_name", "segment_name"; one time step per frame (MDAnalysis's times, ps), each update reads its frame only. Opening a trajectory takes the topology beside it with the same name (adk.xtc: adk.tpr, adk.gro, adk.psf, adk.pdb, ...); or set File Name to the topology and Trajectory File Name to the trajectory.</Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0">
        <FileListDomain name="files"/>
        <Documentation>The topology (or a trajectory with its topology beside it).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TrajectoryFileName" command="SetTrajectoryFileName"
        number_of_elements="1" animateable="0" default_values="">
        <FileListDomain name="files"/>
        <Documentation>The trajectory of the topology (empty: the topology's own frames).</Documentation>
        <Hints>
          <FileChooser extensions="xtc trr dcd nc ncdf" file_description="Trajectories"/>
        </Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="xtc trr dcd nc ncdf" file_description="MD trajectory with its topology beside it (ParticleAO, MDAnalysis)"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="ParticlePQRReader" class="vtkParticlePQRReader" label="ParticleAO PQR Reader">
      <Documentation short_help="Reads PQR (ParticleAO: radii and charges from the file) files as particles.">Points with one vertex each, point array "radius" (from the file, else Bondi van der Waals radii by element) and the file's other columns. A bad file gives an error with its line number.</Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="pqr" file_description="PQR (ParticleAO: radii and charges from the file)"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="ParticleGROReader" class="vtkParticleGROReader" label="ParticleAO GRO Reader">
      <Documentation short_help="Reads GROMACS GRO (ParticleAO, nm) files as particles.">Points with one vertex each, point array "radius" (from the file, else Bondi van der Waals radii by element) and the file's other columns. A bad file gives an error with its line number.</Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The file to read.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="gro" file_description="GROMACS GRO (ParticleAO, nm)"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="ParticleXYZReader" class="vtkParticleXYZReader" label="ParticleAO XYZ Reader">
      <Documentation short_help="Reads XYZ (ParticleAO) files as particles.">Points with one vertex each, point array "radius" (from the file, else Bondi van der Waals radii by element) and the file's other columns. A bad file gives an error with its line number.</Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The file to read.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="xyz" file_description="XYZ (ParticleAO)"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="ParticleLAMMPSDumpReader" class="vtkParticleLAMMPSDumpReader" label="ParticleAO LAMMPS Dump Reader">
      <Documentation short_help="Reads LAMMPS dump (ParticleAO) files as particles.">Points with one vertex each, point array "radius" (from the file, else Bondi van der Waals radii by element) and the file's other columns. A bad file gives an error with its line number.</Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The file to read.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="DefaultRadius" command="SetDefaultRadius"
        number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Radius of every particle when the dump has no radius or diameter column.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper/>
      </DoubleVectorProperty>
      <Hints>
        <ReaderFactory extensions="lammpstrj dump" filename_patterns="dump.*" file_description="LAMMPS dump (ParticleAO)"/>
      </Hints>
    </SourceProxy>
    <SourceProxy name="ParticleLAMMPSDataReader" class="vtkParticleLAMMPSDataReader" label="ParticleAO LAMMPS Data Reader">
      <Documentation short_help="Reads LAMMPS data, atom style sphere (ParticleAO) files as particles.">Points with one vertex each, point array "radius" (from the file, else Bondi van der Waals radii by element) and the file's other columns. A bad file gives an error with its line number.</Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
        animateable="0" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The file to read.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="data lmp" filename_patterns="data.*" file_description="LAMMPS data, atom style sphere (ParticleAO)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
  <ProxyGroup name="filters">
    <SourceProxy name="ParticleVoxelizer" class="vtkPParticleVoxelizer" label="Particle Voxelizer">
      <Documentation
        short_help="Voxel density of spheres (particles) on the GPU, with its mip pyramid."
        long_help="Voxel density of particles given as points (sphere centres) with a radius array.">
        Turns particles into the voxel density d = min(1, sum of |sphere ∩ voxel| / h³) on a
        uniform grid, and its mip pyramid (each coarser voxel the mean of its 2×2×2 children).
        The particles are binned in a hashed uniform grid on the GPU; voxels are filled by
        gathering (one GPU thread per voxel, no atomics) or scattering (one per particle, atomic
        adds). Output port 0 is the finest level (point scalars "density", the point (i,j,k) at
        the centre of voxel (i,j,k)); port 1 holds every level as a multiblock. Field data carries
        per-stage times, the method and the backend used. In parallel (pvbatch, pvserver) every
        rank computes its share of one global grid, with the other ranks' particles that reach
        it; the output is a distributed image, voxel for voxel the one-process result.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"
          optional="1"/>
        <Documentation>Particles: points are the sphere centres.</Documentation>
      </InputProperty>
      <StringVectorProperty name="RadiusArray" label="Radius Array" command="SetInputArrayToProcess"
        number_of_elements="5" element_types="0 0 0 0 2" default_values="0;0;0;0;radius" default_values_delimiter=";">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array"
          none_string="(constant radius)">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Point array with each particle's radius; default "radius" (what the
          ParticleAO readers write). When the input has no array of that name, or with
          "(constant radius)", every particle has the constant Radius.</Documentation>
        <Hints>
          <!-- Keep "radius" whether or not the input has been updated when the filter is made:
               a script's OpenDataFile does not update the reader, so the domain would hold only
               "(constant radius)" and be the default in one process, not under MPI (issue 14). -->
          <NoDefault/>
        </Hints>
      </StringVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1"
        default_values="1.0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Radius of every particle when there is no radius array.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1"
        default_values="128">
        <IntRangeDomain name="range" min="1" max="1024"/>
        <Documentation>Voxels along the longest edge of the bounds.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto"/>
          <Entry value="1" text="Gather"/>
          <Entry value="2" text="Scatter"/>
          <Entry value="3" text="Scatter (sorted)"/>
        </EnumerationDomain>
        <Documentation>How voxels are filled on the GPU. Auto picks the one with less estimated
          work; Gather on very polydisperse data gathers the small particles and scatters the
          few large ones.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Coverage" command="SetCoverage" number_of_elements="1"
        default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact"/>
          <Entry value="1" text="Sampled"/>
        </EnumerationDomain>
        <Documentation>Exact: the closed-form volume of sphere ∩ voxel. Sampled: the fraction of
          SamplesPerAxis³ sub-samples inside the sphere.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SamplesPerAxis" command="SetSamplesPerAxis"
        number_of_elements="1" default_values="4">
        <IntRangeDomain name="range" min="1" max="16"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Coverage"
            value="1"/>
        </Hints>
        <Documentation>Sub-samples per axis for Sampled coverage.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfLevels" command="SetNumberOfLevels"
        number_of_elements="1" default_values="0" panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="32"/>
        <Documentation>Pyramid levels including level 0; 0 = down to 1×1×1.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Bounds" command="SetBounds" number_of_elements="6"
        default_values="0 1 0 1 0 1" panel_visibility="advanced">
        <Documentation>Fixed bounds (used when UseBounds is on), e.g. one grid for all time
          steps.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseBounds" command="SetUseBounds" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Use the fixed Bounds instead of the particles' bounds.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Backend" command="SetBackend" number_of_elements="1"
        default_values="0" panel_visibility="advanced">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Auto"/>
          <Entry value="1" text="GPU"/>
          <Entry value="2" text="CPU (reference)"/>
        </EnumerationDomain>
        <Documentation>Auto uses the GPU (headless OpenGL 4.3) where it is known faster: not on
          a GL that runs on the CPU (llvmpipe, softpipe, swrast, SwiftShader), where the CPU
          kernels are; without any GL, the CPU with a warning. Field data backend_reason says
          why.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SplitLargeParticles" command="SetSplitLargeParticles"
        number_of_elements="1" default_values="1" panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>On polydisperse data, gather the small particles and scatter the few
          large ones.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="AutoGatherFactor" command="SetAutoGatherFactor"
        number_of_elements="1" default_values="1.0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Auto picks Gather when its estimated work is at most this times the
          scatter's.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Density" index="0"/>
      <OutputPort name="Pyramid" index="1"/>
      <Hints>
        <ShowInMenu category="ParticleAO"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
