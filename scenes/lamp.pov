// lamp.pov: a Tiffany-style dome lamp on a side table against a plaster
// wall, lit from inside: the shade's pieces glow and throw their colours on
// the wall and the table top.
//
// The shade is one glassgen rose window (scenes/lamp.windows) wrapped over
// a surface of revolution (pov/glass_surfaces.inc): a spherical cap with a
// flared skirt, the window's centre at the top, its rim on the shade's rim.
// Animated (`make animate SCENE=lamp`), the shade turns slowly, so its
// coloured patches drift over the wall.
//
// Render: make scene SCENE=lamp QUALITY=draft|preview|final
// Declares read: Quality (0 draft, 1 preview, 2 final), Turn (degrees the
// shade is turned; default 40 * clock when animated, else 0).
// Units: metres.
#version 3.7;

#ifndef(Quality) #declare Quality = 1; #end
#ifndef(Turn) #declare Turn = (clock_on ? 40 * clock : 0); #end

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
#include "Shade.inc"

// Without radiosity (draft) a little ambient stands in for bounced light.
#default { finish { ambient 0.03 diffuse 0.7 } }

// ---- The room: a warm plaster wall, a dark wooden side table, a floor.
#declare Wall_Z = 0.42;
#declare Table_Y = 0.72;
plane { -z, -Wall_Z
  texture {
    pigment { granite color_map { [0 rgb <0.80, 0.76, 0.68>] [1 rgb <0.74, 0.70, 0.62>] } scale 0.4 }
    normal { granite 0.06 scale 0.05 }
    finish { diffuse 0.8 }
  }
}
plane { y, 0 texture { pigment { rgb <0.22, 0.15, 0.10> } finish { diffuse 0.6 } } }
#declare Wood = texture {
  pigment {
    wood turbulence 0.06 octaves 3
    color_map { [0 rgb <0.20, 0.09, 0.04>] [0.6 rgb <0.27, 0.13, 0.06>] [1 rgb <0.16, 0.07, 0.03>] }
    scale 0.025 rotate y * 90
  }
  finish { diffuse 0.6 specular 0.4 roughness 0.01 reflection { 0.02, 0.06 } }
}
union {
  box { <-0.55, Table_Y - 0.04, -0.32>, <0.55, Table_Y, 0.38> }
  #for (I, -1, 1, 2)
    #for (J, -1, 1, 2)
      box { <I * 0.5 - 0.025, 0, J * 0.3 + 0.03 - 0.025>, <I * 0.5 + 0.025, Table_Y - 0.04, J * 0.3 + 0.03 + 0.025> }
    #end
  #end
  texture { Wood }
}

// ---- The lamp: a bronze base and stem, the shade on top.
#declare Bronze = texture {
  pigment { rgb <0.30, 0.20, 0.09> }
  normal { granite 0.1 scale 0.01 }
  finish { diffuse 0.5 specular 0.5 roughness 0.02 metallic reflection { 0.12 metallic } }
}
// Shade profile (metres, apex at y = 0): a spherical cap of radius 0.25 m
// down to 60 degrees, then a skirt flaring out 15 mm over 60 mm.
#declare Cap_R = 0.25;
#declare Cap_Theta = radians(60);
#declare K_Cap = 48;
#declare K_Skirt = 8;
#declare Prof_R = array[K_Cap + K_Skirt + 1];
#declare Prof_Y = array[K_Cap + K_Skirt + 1];
#for (I, 0, K_Cap)
  #declare Prof_R[I] = Cap_R * sin(Cap_Theta * I / K_Cap);
  #declare Prof_Y[I] = Cap_R * (cos(Cap_Theta * I / K_Cap) - 1);
#end
#for (I, 1, K_Skirt)
  #declare Prof_R[K_Cap + I] = Prof_R[K_Cap] + 0.015 * I / K_Skirt;
  #declare Prof_Y[K_Cap + I] = Prof_Y[K_Cap] - 0.06 * I / K_Skirt;
#end
#declare Shade_Surface = SG_Revolution(array[2] { Prof_R, Prof_Y }, 1, 1);
#declare Shade_Top = Table_Y + 0.56;                // apex height
#declare Shade_Rim = Prof_Y[K_Cap + K_Skirt];       // rim, below the apex (negative)

union {
  // The shade: its glass pieces and came, mapped onto the surface.
  Shade_On_Surface(Shade_Surface)
  // A frosted inner shell that glows where the bulbs light it, so the
  // pieces read as lit glass (seen through them; it neither blocks the
  // bulbs' light nor feeds radiosity).
  object {
    SG_Revolution_Mesh(Shade_Surface, 24, 96)
    // 7 mm inside the glass everywhere: shrunk about the cap's centre.
    translate y * Cap_R scale 0.97 translate -y * Cap_R
    texture {
      gradient y
      texture_map {
        [0.0 pigment { rgb <1, 0.86, 0.62> } finish { ambient 0 diffuse 0 emission 0.9 }]
        [1.0 pigment { rgb <1, 0.82, 0.55> } finish { ambient 0 diffuse 0 emission 0.35 }]
      }
      scale -Shade_Rim translate y * Shade_Rim
    }
    no_shadow no_radiosity
  }
  // Vase cap and finial over the top, a ring round the rim.
  intersection {
    sphere { <0, -Cap_R, 0>, Cap_R + 0.004 }
    plane { -y, -(Cap_R * (cos(radians(10)) - 1)) }
    texture { Bronze }
  }
  sphere { <0, 0.012, 0>, 0.014 texture { Bronze } }
  torus { Prof_R[K_Cap + K_Skirt], 0.004 translate y * Shade_Rim texture { Bronze } }
  rotate y * Turn
  translate y * Shade_Top
}
// The base and stem, and the bulbs.
union {
  cylinder { <0, Table_Y, 0>, <0, Table_Y + 0.015, 0>, 0.11 }
  cone { <0, Table_Y + 0.015, 0>, 0.095, <0, Table_Y + 0.07, 0>, 0.035 }
  cylinder { <0, Table_Y + 0.07, 0>, <0, Shade_Top - 0.02, 0>, 0.011 }
  sphere { <0, Table_Y + 0.2, 0>, 0.02 scale <1, 1.6, 1> translate y * -(Table_Y + 0.2) * 0.6 }
  // Three arms to the sockets under the shade.
  #for (K, 0, 2)
    cylinder { <0, Shade_Top - 0.13, 0>, <0.07, Shade_Top - 0.12, 0>, 0.005 rotate y * (120 * K + 30) }
  #end
  texture { Bronze }
}
#declare Bulb_Y = Shade_Top - 0.10;
#for (K, 0, 2)
  #local B = vrotate(<0.07, Bulb_Y, 0>, y * (120 * K + 30));
  sphere { B, 0.022
    texture { pigment { rgb <1, 0.92, 0.8> } finish { ambient 0 diffuse 0 emission 2 } }
    no_shadow no_radiosity
  }
  light_source { B, rgb <1.0, 0.84, 0.62> * 0.45
    fade_distance 0.5 fade_power 2
    #if (Quality > 1) area_light 0.03 * x, 0.03 * z, 3, 3 adaptive 1 jitter circular orient #end
  }
#end

camera {
  perspective
  location <-0.32, 1.12, -1.30>
  look_at  <0.0, 1.06, 0.1>
  right    x * image_width / image_height
  angle    44
}
