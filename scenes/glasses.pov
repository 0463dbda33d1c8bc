// glasses.pov: every glass type of pov/glass_types.inc side by side in one
// backlit window, with a garden behind it to see through.
//
// The window is scenes/glasses.windows (a 4 x 3 grid from the built-in
// catalogue); each piece is built by Gl_Real() in its own glass, and this
// scene sets which: row by row from the top, smooth amber cathedral,
// hammered, seedy, rippled (vertical grain), granite, glue-chip (clear),
// white and red opalescent, red-amber streaky (grain 30 degrees), blue
// wispy (grain 150), amber ring mottle, cobalt iridescent.
// Transparent glass shows the striped fence and trees behind it, bent by
// its surface; opalescent glass hides them and glows in the sun behind.
//
// Render: make scene SCENE=glasses QUALITY=draft|preview|final
// Declares read: Quality (0 draft, 1 preview, 2 final). Units: metres.
#version 3.7;
#ifndef(Quality) #declare Quality = 1; #end

global_settings { assumed_gamma 1.0 max_trace_level 14 }

#include "stainedglass.inc"
#include "Gl.inc"

// ---- Which glass each piece shows, by catalogue code, row by row from the
// top left (the grid's cells run row by row from the bottom left).
#declare Show = array[12] { "O01", "O05", "S01", "W02",
                            "K13", "K14", "K15", "M01",
                            "K03", "K11", "K12", "I02" }
#declare Grain = array[12] { 0, 0, 30, 150,  90, 0, 0, 0,  0, 0, 0, 0 }
#macro Glass_Index(Code)
  #local G = -1;
  #for (K, 0, Gl_Glass_Count - 1) #if (strcmp(Gl_Glass_Codes[K], Code) = 0) #local G = K; #end #end
  #if (G < 0) #error concat("glasses.pov: no glass ", Code, " in the catalogue\n") #end
  G
#end
#for (I, 0, Gl_Piece_Count - 1)
  // The piece's grid position from its centre.
  #local S = Gl_Piece_Start[I];
  #local C = <0, 0>;
  #for (K, S, Gl_Piece_Start[I + 1] - 1) #local C = C + Gl_Piece_Points[K]; #end
  #local C = C / (Gl_Piece_Start[I + 1] - S);
  #local Slot = (2 - floor(C.y / 150)) * 4 + floor(C.x / 150);
  #declare Gl_Piece_Glass[I] = Glass_Index(Show[Slot]);
  #declare Gl_Piece_Color[I] = Gl_Glass_Colors[Gl_Piece_Glass[I]];
  #declare Gl_Piece_Grain[I] = Grain[Slot];
#end

// ---- The window upright in a dark wall, bottom centre at the origin, sill
// at 1 m; it faces -z (the room), the garden is behind (+z). The glass is
// at the wall's outer face, so the sun reaches all of it.
#declare Sill = 1.0;
object { SG_Place_Metres(Gl_Real(), Gl_Width, Gl_Height, <0, Sill, 0>) }
difference {
  box { <-2.5, 0, -0.26>, <2.5, 3, 0.02> }
  box { <-Gl_Width / 2000 + 0.005, Sill + 0.005, -1>, <Gl_Width / 2000 - 0.005, Sill + Gl_Height / 1000 - 0.005, 1> }
  pigment { rgb <0.22, 0.2, 0.18> } finish { ambient 0 diffuse 0.6 }
}

// ---- The garden behind: a striped fence 1.2 m back, trees, the sky. The
// sun is behind it, so their faces towards the window are lit by the sky
// alone (ambient here: no radiosity), and they cast no shadow on the glass.
plane { -z, -1.2
  pigment { gradient x color_map { [0 rgb <0.55, 0.42, 0.3>] [0.5 rgb <0.55, 0.42, 0.3>] [0.5 rgb <0.85, 0.8, 0.7>] [1 rgb <0.85, 0.8, 0.7>] } scale 0.08 }
  finish { ambient 0.8 diffuse 0.3 }
  clipped_by { plane { y, 1.3 } }
  no_shadow
}
#declare R = seed(7);
#for (K, 0, 14)
  sphere { <-1.6 + K * 0.23 + 0.1 * rand(R), 1.55 + 0.25 * rand(R), 1.6 + 0.5 * rand(R)>, 0.18 + 0.08 * rand(R)
    pigment { rgb <0.16, 0.36 + 0.1 * rand(R), 0.12> } normal { bumps 0.6 scale 0.03 } finish { ambient 0.9 diffuse 0.3 }
    no_shadow
  }
#end
sky_sphere { pigment { gradient y color_map { [0 rgb <1.1, 1.1, 1.05>] [0.4 rgb <0.55, 0.7, 1.0>] } } }
// The sun behind the window, high and to the left; a little room light.
light_source { <-1.5, 5, 12>, rgb <1.0, 0.96, 0.88> * 2.0
  #if (Quality >= 2) area_light 0.6 * x, 0.6 * y, 4, 4 adaptive 1 jitter circular orient #end
}
light_source { <1.5, 2.5, -3>, rgb 0.12 shadowless }
plane { y, 0 pigment { rgb <0.3, 0.28, 0.25> } finish { ambient 0 diffuse 0.7 } clipped_by { plane { z, 0 } } }
plane { y, 0 pigment { rgb <0.2, 0.32, 0.12> } finish { ambient 0.6 diffuse 0.4 } clipped_by { plane { -z, 0 } } }

camera {
  location <0.25, 1.25, -1.3>
  look_at <0, Sill + Gl_Height / 2000, 0>
  angle 34
  right x * image_width / image_height
}
