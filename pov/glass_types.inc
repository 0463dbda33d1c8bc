// glass_types.inc: the kinds of glass a window is built from, as POV-Ray
// textures and interiors for a piece modelled as a thin closed solid.
//
// Hand-written; POV-Ray 3.7 include conventions. Units are millimetres, as
// in a generated NAME.inc: the piece lies in the x-y plane, its faces at
// z = -SG_Glass_Thickness / 2 and +SG_Glass_Thickness / 2, seen from -z.
// A grain angle is in degrees in the x-y plane, counter-clockwise from +x:
// the direction streaks and ripples run in.
//
// Each glass is a type and a surface (the names of the catalogue, see
// docs/glass.md):
//   types     cathedral  transparent: the view through it stays, coloured
//             opalescent milky: light goes through, the view does not
//             streaky    two colours drawn out along the grain
//             wispy      white opal wisps along the grain in a clear colour
//             mottled    round darker spots (ring mottle)
//             iridescent cathedral with a thin-film sheen on the face
//   surfaces  smooth, hammered (round dimples), seedy (trapped bubbles),
//             rippled (ridges across the grain), granite (a fine grain),
//             glue-chip (fern-like chipped frost)
// Transparent glass (cathedral, iridescent) is a closed solid: its surface
// is a normal on both faces and it refracts (ior), so a textured piece
// bends what is seen through it. Each face filters by the square root of
// the glass colour, so light through the piece (two faces) keeps the
// colour, at any scale the scene places it (an interior's fade_distance
// would not scale with the window). Glass with opal in it is one surface (SG_Glass_Piece says why):
// its surface shows in highlights only.
//
// Contents:
//   SG_Glass_Thickness                        piece thickness, mm (declare first to change)
//   SG_Glass_Ior                              refractive index of soda-lime glass
//   SG_N_Glass_Surface(Surface, Grain)        the surface normal of a glass
//   SG_P_Glass(Type, C1, C2, Grain)           the pigment of a glass (clear for cathedral)
//   SG_F_Glass_Type(Type)                     its finish
//   SG_T_Glass(Type, Surface, C1, C2, Grain)  its texture (pigment, normal, finish)
//   SG_I_Glass_Type(Type)                     its interior (ior)
//   SG_Glass_Opal(Type)                       true for the glasses with opal (single surfaces)
//   SG_Glass_Piece(Points, Type, Surface, C1, C2, Grain)   one piece of its outline
//   SG_Glass_Type_Known(Type), SG_Glass_Surface_Known(Surface)   validity checks
//
// Opalescent glass is two-sided diffuse (finish diffuse A, B): a piece
// lit from behind shows the light on its front face. Of POV-Ray 3.7's three
// ways to diffuse light through a surface it is the cheapest by far to
// trace and needs no global setting (docs/glass.md has the measurement).
// Suggested test render: scenes/glasses.pov.

#ifndef(Glass_Types_Inc_Temp)
#declare Glass_Types_Inc_Temp = version;
#version 3.7;

#ifdef(View_POV_Include_Stack)
  #debug "including glass_types.inc\n"
#end

#ifndef(SG_Glass_Thickness) #declare SG_Glass_Thickness = 3; #end
#ifndef(SG_Glass_Ior) #declare SG_Glass_Ior = 1.52; #end

// SG_Glass_Type_Known(Type), SG_Glass_Surface_Known(Surface)
// Input:  a type or surface name (string).
// Output: true when glass_types.inc knows it.
#macro SG_Glass_Type_Known(Type)
  (strcmp(Type, "cathedral") = 0 | strcmp(Type, "opalescent") = 0 | strcmp(Type, "streaky") = 0 |
   strcmp(Type, "wispy") = 0 | strcmp(Type, "mottled") = 0 | strcmp(Type, "iridescent") = 0)
#end
#macro SG_Glass_Surface_Known(Surface)
  (strcmp(Surface, "smooth") = 0 | strcmp(Surface, "hammered") = 0 | strcmp(Surface, "seedy") = 0 |
   strcmp(Surface, "rippled") = 0 | strcmp(Surface, "granite") = 0 | strcmp(Surface, "glue-chip") = 0)
#end

// SG_N_Glass_Surface(Surface, Grain)
// Input:  Surface, one of the surface names above; Grain, degrees.
// Output: a normal { } for the surface (smooth: a flat one).
#macro SG_N_Glass_Surface(Surface, Grain)
  #if (!SG_Glass_Surface_Known(Surface))
    #error concat("SG_N_Glass_Surface: unknown surface \"", Surface, "\"\n")
  #end
  #if (strcmp(Surface, "hammered") = 0)
    // Round dimples ~12 mm across, close packed.
    normal { dents 0.6 scale 6 }
  #elseif (strcmp(Surface, "seedy") = 0)
    // Bubbles: a small steep lens round each crackle nucleus that lies
    // close to the piece's plane; elsewhere flat. The plane cuts the 3-D
    // nuclei at random depths, so the bubbles come in sizes (up to ~1.2 mm).
    normal {
      crackle form <1, 0, 0> metric 2
      slope_map { [0 <0, 4>] [0.22 <0.35, 0>] [0.22 <0, 0>] [1 <0, 0>] }
      scale 5
    }
  #elseif (strcmp(Surface, "rippled") = 0)
    // Ridges 8 mm apart running along the grain, a little wavy.
    normal { gradient y, 1.2 sine_wave scale 8 warp { turbulence <0.3, 0.1, 0> } rotate Grain * z }
  #elseif (strcmp(Surface, "granite") = 0)
    // A fine, dense grain.
    normal { granite 0.12 scale 10 }
  #elseif (strcmp(Surface, "glue-chip") = 0)
    // Chips flaked off by drying glue: irregular flat facets with sharp
    // ridges between them, fern-like where turbulence draws them out.
    normal { crackle 0.7 scale 12 warp { turbulence 0.5 octaves 3 } }
  #else
    normal { bumps 0 }
  #end
#end

// SG_P_Glass(Type, C1, C2, Grain)
// Input:  Type; C1 the glass colour (rgb, linear), C2 its second colour
//         (streaky: the other colour drawn into C1; wispy: the wisps;
//         mottled: the spots; otherwise unused); Grain, degrees.
// Output: the pigment of a piece's faces. Transparent glass filters by
//         sqrt(C1) on each face; streaks, wisps and spots are partly
//         opaque: they scatter light (finish diffuse) as the opal in real
//         streaky glass does.
#macro SG_P_Glass(Type, C1, C2, Grain)
  #if (!SG_Glass_Type_Known(Type))
    #error concat("SG_P_Glass: unknown type \"", Type, "\"\n")
  #end
  #local A = rgb C1;
  #local B = rgb C2;
  #if (strcmp(Type, "opalescent") = 0)
    // Milky: lets 4 percent through unscattered, the rest is diffused.
    pigment { color A filter 0.04 }
  #elseif (strcmp(Type, "streaky") = 0)
    // Two colours in bands 1-6 mm wide, 60 mm long, along the grain.
    pigment {
      bozo turbulence <0.6, 0.08, 0.2> octaves 4
      color_map { [0.0 A filter 0.92] [0.42 A filter 0.92] [0.58 B filter 0.6] [1.0 B filter 0.6] }
      scale <60, 3, 3> rotate Grain * z
    }
  #elseif (strcmp(Type, "wispy") = 0)
    // Thin white-opal wisps over a clear colour.
    pigment {
      bozo turbulence <0.8, 0.1, 0.2> octaves 5
      color_map { [0.0 A filter 0.92] [0.55 A filter 0.92] [0.75 B filter 0.35] [1.0 B filter 0.2] }
      scale <50, 2.5, 2.5> rotate Grain * z
    }
  #elseif (strcmp(Type, "mottled") = 0)
    // Round spots ~8 mm across, denser at their centres.
    pigment {
      crackle form <1, 0, 0> metric 2
      color_map { [0.0 B filter 0.35] [0.2 B filter 0.5] [0.32 A filter 0.92] [1.0 A filter 0.92] }
      scale 9 warp { turbulence 0.25 }
    }
  #else
    // Transparent: each of the two faces a ray crosses filters by sqrt(C1).
    pigment { rgbf <sqrt(max(0, A.red)), sqrt(max(0, A.green)), sqrt(max(0, A.blue)), 1> }
  #end
#end

// SG_F_Glass_Type(Type)
// Input:  Type.
// Output: the finish of a piece's faces: a sharp highlight and a faint
//         reflection for all; opalescent and the opal in streaky, wispy and
//         mottled glass diffuse light from either side (diffuse front,
//         back); iridescent glass adds a thin-film sheen (irid).
#macro SG_F_Glass_Type(Type)
  #if (strcmp(Type, "opalescent") = 0)
    finish { ambient 0 emission 0 diffuse 0.35, 0.9 specular 0.35 roughness 0.01 reflection { 0.03, 0.06 } }
  #elseif (strcmp(Type, "streaky") = 0 | strcmp(Type, "wispy") = 0 | strcmp(Type, "mottled") = 0)
    finish { ambient 0 emission 0 diffuse 0.3, 0.8 specular 0.5 roughness 0.006 reflection { 0.03, 0.06 } }
  #elseif (strcmp(Type, "iridescent") = 0)
    finish { ambient 0 emission 0 diffuse 0.06 specular 0.7 roughness 0.004 reflection { 0.06, 0.12 }
      irid { 0.5 thickness 0.6 turbulence 0 } }
  #else
    finish { ambient 0 emission 0 diffuse 0 specular 0.6 roughness 0.004 reflection { 0.03, 0.06 } }
  #end
#end

// SG_T_Glass(Type, Surface, C1, C2, Grain)
// Input:  as SG_P_Glass and SG_N_Glass_Surface.
// Output: the texture of a piece's faces.
// The texture is scaled by 25 about the origin, its pigment and normal
// back by 1/25: irid's thickness turbulence, which has no scale of its own,
// then varies over ~25 mm (a film's slow colour bands) instead of 1 mm.
#macro SG_T_Glass(Type, Surface, C1, C2, Grain)
  #local P = SG_P_Glass(Type, C1, C2, Grain)
  #local N = SG_N_Glass_Surface(Surface, Grain)
  texture {
    pigment { P scale 1 / 25 }
    normal { N scale 1 / 25 }
    SG_F_Glass_Type(Type)
    scale 25
  }
#end

// SG_I_Glass_Type(Type)
// Input:  Type (every glass refracts alike).
// Output: the interior of a transparent piece: soda-lime glass's ior.
#macro SG_I_Glass_Type(Type)
  interior { ior SG_Glass_Ior }
#end

// SG_Glass_Opal(Type)
// Input:  Type.
// Output: true for the glasses that diffuse light through opal
//         (opalescent, streaky, wispy, mottled). SG_Glass_Piece makes them
//         a single surface: a closed solid would shadow its own front face
//         by its back face, and the front face's back-lit diffusion is what
//         makes them glow.
#macro SG_Glass_Opal(Type)
  (strcmp(Type, "opalescent") = 0 | strcmp(Type, "streaky") = 0 | strcmp(Type, "wispy") = 0 |
   strcmp(Type, "mottled") = 0)
#end

// SG_Glass_Piece(Points, Type, Surface, C1, C2, Grain)
// Input:  Points, the piece's outline (array of 2-D points in mm, either
//         orientation, not closed); the glass as for SG_T_Glass.
// Output: cathedral and iridescent glass: a prism SG_Glass_Thickness thick
//         about z = 0 that refracts through its textured faces and absorbs
//         to C1; the opal glasses (SG_Glass_Opal): one polygon at z = 0
//         whose pigment filters (once) and diffuses.
#macro SG_Glass_Piece(Points, Type, Surface, C1, C2, Grain)
  #local N = dimension_size(Points, 1);
  #if (N < 3)
    #error "SG_Glass_Piece: a piece needs at least 3 points\n"
  #end
  #if (SG_Glass_Opal(Type))
    polygon { N + 1, #for (K, 0, N - 1) Points[K], #end Points[0]
      SG_T_Glass(Type, Surface, C1, C2, Grain)
    }
  #else
    prism { linear_sweep linear_spline -SG_Glass_Thickness / 2, SG_Glass_Thickness / 2, N + 1,
      #for (K, 0, N - 1) Points[K], #end Points[0]
      rotate -90 * x
      SG_T_Glass(Type, Surface, C1, C2, Grain)
      SG_I_Glass_Type(Type)
    }
  #end
#end

#version Glass_Types_Inc_Temp;
#end
