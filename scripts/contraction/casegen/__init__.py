"""What a case renders: templates, the gmsh mesh, wall STLs, inlet profiles."""
