#version 430 core
// First of every ParticleAO compute shader (ComputeProgram::Build); the defines follow it.
