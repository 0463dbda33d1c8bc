// turtle.pov: a turtle with a mosaiced stained-glass shell, close up.
// The turtle is modelled here from primitives (scenes/turtle_parts.inc);
// its domed shell carries one glassgen rose window seamlessly (pov/
// glass_surfaces.inc): the window's centre is the shell's apex and its rim
// the shell's rim, so the glass pieces and their came, modelled and
// following the dome, run coherently over the whole shell. Low sun through
// the shell throws its colours on the sand.
//
// Render: make scene SCENE=turtle QUALITY=draft|preview|final
// Declares read: Quality (0 draft, 1 preview, 2 final).
// Units: metres.
#version 3.7;

#ifndef(Quality) #declare Quality = 1; #end

global_settings {
  assumed_gamma 1.0
  max_trace_level 16
  #if (Quality > 0)
    radiosity {
      pretrace_start 0.08
      pretrace_end   (Quality > 1 ? 0.005 : 0.02)
      count          (Quality > 1 ? 150 : 45)
      nearest_count  (Quality > 1 ? 10 : 5)
      error_bound    (Quality > 1 ? 0.6 : 1.2)
      recursion_limit 1
      low_error_factor 0.5
      minimum_reuse  0.015
      brightness     1.0
      normal on
    }
  #end
}

#include "stainedglass.inc"
#include "glass_surfaces.inc"
#include "turtle_parts.inc"
#include "Shell.inc"

#default { finish { ambient 0.06 diffuse 0.7 } }

camera {
  perspective
  location <-1.02, 0.84, -1.06>
  look_at  <0.0, 0.12, -0.1>
  right    x * image_width / image_height
  angle    46
}

sky_sphere {
  pigment {
    gradient y
    color_map {
      [0.0 rgb <1.00, 0.92, 0.80>]
      [0.25 rgb <0.62, 0.75, 1.00>]
      [1.0 rgb <0.30, 0.48, 0.95>]
    }
  }
}
// Low afternoon sun from behind the turtle, so the shell's coloured
// shadow falls towards the camera.
light_source {
  vnormalize(<0.8, 0.78, 1.25>) * 1000
  rgb <1.6, 1.40, 1.12> * 1.15
  parallel point_at 0
}

// Sand with ripples and a few pebbles.
plane { y, 0
  texture {
    pigment { granite color_map { [0 rgb <0.56, 0.45, 0.31>] [1 rgb <0.46, 0.36, 0.24>] } scale 0.05 }
    normal { average normal_map {
      [1 wrinkles 0.35 scale 0.03]
      [1 waves 0.25 scale <0.12, 1, 0.5> rotate y * 25 turbulence 0.4]
    } }
    finish { ambient 0.05 diffuse 0.75 }
  }
}
#declare Seed = seed(7);
#declare Pebbles = 0;
#while (Pebbles < 14)
  #local P = <rand(Seed) * 3.0 - 1.2, 0, rand(Seed) * 3.0 - 0.8>;
  #if (vlength(P * <1, 0, 1.3>) > 1.05)
    sphere { 0, 1 scale <0.02 + 0.035 * rand(Seed), 0.012 + 0.01 * rand(Seed), 0.018 + 0.03 * rand(Seed)>
      rotate y * 360 * rand(Seed) translate P - y * 0.004
      texture { pigment { granite color_map { [0 rgb <0.26, 0.22, 0.19>] [1 rgb <0.50, 0.44, 0.38>] } scale 0.02 }
                normal { granite 0.2 scale 0.01 }
                finish { specular 0.2 roughness 0.03 } } }
    #declare Pebbles = Pebbles + 1;
  #end
#end

// The turtle.
union {
  object { TP_Body }
  object { TP_Rim }
  // The glass shell.
  object {
    Shell_On_Surface(SG_Revolution(SG_Profile_Dome(TP_Shell_C, TP_Shell_Pw, 64), TP_Shell_A, TP_Shell_B))
    translate y * TP_Rim_Y
  }
  rotate y * -28
}
