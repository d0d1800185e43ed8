<ServerManagerConfiguration>
  <!-- ParticleAO's proxies. The voxelizer filter, VDB writer and AO representation are added by
       the issues that build them; the plugin already carries the modules and their wrapping. -->
</ServerManagerConfiguration>
