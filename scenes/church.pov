// church.pov: "Church of the Ellipsoid and Latter-Day Stains" - a stone nave
// with three stained-glass windows (lancet, round-headed arch, tall apse
// lancet; different sizes and cell sizes), a marble table whose top is
// lead-free stained glass, and a stained-glass ellipsoid standing through
// the table top. Sunlight through the windows throws coloured patches on
// the floor and walls (filtered shadows, no photons needed), a candle next
// to the table is a point light with shadows, radiosity lights the rest.
//
// Render: make scene SCENE=church QUALITY=draft|preview|final
//   (scenes/render.sh generates the windows of scenes/church.windows into
//   the working directory and passes scenes/quality/<QUALITY>.ini).
// Declares read: Quality (0 draft, 1 preview, 2 final), Photons (0/1,
// optional photon-mapped sun light instead of filtered shadows only),
// Shafts (0/1, optional dusty air showing coloured sun shafts; ~10x slower),
// View (0 the nave; 1 close-up of the near lancet; 2 looking down at its
// sun patch on the floor - views 1 and 2 are used by the tests), Day (0
// sunrise .. 1 sunset, night outside; default: clock when animated, else 0.34).
// Units: metres (the generated windows are in mm and are scaled by 0.001).
#version 3.7;

#ifndef(Quality) #declare Quality = 1; #end
#ifndef(Photons) #declare Photons = 0; #end
#ifndef(View) #declare View = 0; #end
#ifndef(Shafts) #declare Shafts = 0; #end

global_settings {
  assumed_gamma 1.0
  max_trace_level 16    // sunlight crosses several glass surfaces
  #if (Quality > 0)
    radiosity {
      pretrace_start 0.08
      pretrace_end   (Quality > 1 ? 0.005 : 0.02)
      count          (Quality > 1 ? 160 : 50)
      nearest_count  (Quality > 1 ? 10 : 5)
      error_bound    (Quality > 1 ? 0.5 : 1.2)
      recursion_limit (Quality > 1 ? 2 : 1)
      low_error_factor 0.5
      gray_threshold 0.0
      minimum_reuse  0.015
      brightness     1.6   // lifts the bounced light only, not the sun patches
      adc_bailout    0.01
      normal on
    }
  #end
  #if (Photons)
    photons { spacing 0.02 autostop 0 jitter 0.4 max_trace_level 8 }
  #end
}

#include "stainedglass.inc"
#include "glass_surfaces.inc"
#include "church_parts.inc"
#include "NaveLancet.inc"
#include "NaveArch.inc"
#include "ApseLancet.inc"
#include "TableTop.inc"
#include "Globe.inc"

// Without radiosity (draft) a little ambient stands in for bounced light;
// with radiosity on, POV-Ray ignores ambient.
#default { finish { ambient 0.05 diffuse 0.7 } }

// ---- Dimensions (metres)
#declare Half_W   = 5.0;   // half the inner width of the nave
#declare Wall_T   = 0.7;   // wall thickness
#declare Wall_H   = 7.5;   // springing line of the vault
#declare Z_Back   = -10;   // entrance wall (behind the camera)
#declare Z_Apse   = 15;    // end wall with the apse window
#declare Mm       = 0.001;

// ---- Camera
camera {
  perspective
  #switch (View)
    #case (1)  // the lower part of the near lancet, from inside
      location <-3.0, 2.75, 4.8>
      look_at  <-5.35, 2.75, 4.8>
      angle    34
    #break
    #case (2)  // straight down onto the lancet's sun patch
      location <-1.3, 3.0, 3.1>
      look_at  <-1.3, 0, 3.1001>
      angle    40
    #break
    #else
      location <2.3, 1.65, -1.6>
      look_at  <-1.3, 1.75, 7.0>
      angle    66
  #end
  right    x * image_width / image_height
}

// ---- Sky and sun (outside)
sky_sphere {
  pigment {
    gradient y
    color_map {
      [0.00 rgb <1.30, 1.35, 1.40>]
      [0.35 rgb <0.75, 0.95, 1.45>]
      [1.00 rgb <0.45, 0.65, 1.30>]
    }
  }
}
// The sun crosses the sky over a day: Day 0 is sunrise, 1 sunset (clock
// when animated: `make animate SCENE=church` makes the coloured patches
// walk over the floor, the pews and the table). Its azimuth turns from the
// apse side (+z) past the left wall (-x, where the windows are) to the
// entrance side; its elevation peaks at 41 degrees. Still renders use
// Day 0.34, mid-morning, the sun at 36 degrees behind the left windows.
// Day < -0.05 or > 1.05 puts the sun below the horizon: night, lit by the
// candle and the lamp alone.
#ifndef(Day) #declare Day = (clock_on ? clock : 0.34); #end
#declare Sun_Az = radians(20 + 140 * Day);
#declare Sun_El = radians(5 + 36 * sin(pi * Day));
#declare Sun_Dir = <-cos(Sun_El) * sin(Sun_Az), sin(Sun_El), cos(Sun_El) * cos(Sun_Az)>;
// Lower sun, warmer and dimmer light (more air on the way).
#declare Sun_Warm = max(0, min(1, sin(Sun_El) / sin(radians(36))));
#if (Sun_El > 0)
light_source {
  Sun_Dir * 1000
  rgb <1.65, 1.45 * (0.75 + 0.25 * Sun_Warm), 1.15 * (0.45 + 0.55 * Sun_Warm)> * 2.2 * (0.5 + 0.5 * Sun_Warm)
  parallel
  point_at 0
  #if (Photons) photons { refraction on reflection off } #end
}
#end
// Sunlit ground outside, seen through the clearest glass.
plane { y, -0.02 texture { pigment { rgb <0.35, 0.42, 0.25> } } }

// ---- Windows
// A window's lower-left corner, the wall it stands in and its facing.
// Left wall: window +x runs along +z, its front (-z) faces into the nave (+x).
#declare Lancet_Z = 4.8;  #declare Lancet_Sill = 2.0;
#declare Arch_Z   = 10.2;  #declare Arch_Sill   = 2.2;
#declare Apse_Sill = 1.75;
#declare T_Lancet = transform { scale Mm rotate y * -90
  translate <-Half_W - Wall_T / 2, Lancet_Sill, Lancet_Z - NaveLancet_Width * Mm / 2> }
#declare T_Arch = transform { scale Mm rotate y * -90
  translate <-Half_W - Wall_T / 2, Arch_Sill, Arch_Z - NaveArch_Width * Mm / 2> }
#declare T_Apse = transform { scale Mm
  translate <-ApseLancet_Width * Mm / 2, Apse_Sill, Z_Apse + Wall_T / 2> }

// With Photons=1 the windows are photon targets: the sun's light through
// them is carried by photons (softer, slower) instead of filtered shadows.
#macro Window_Photons()
  #if (Photons) photons { target 1.0 refraction on reflection off collect off } #end
#end
// Draft renders without antialiasing, where sub-pixel came bars would
// alias: the main draft view shows the glass only, whose texture carries
// the lead layer (prefiltered coverage). Preview and final, and the test
// close-ups, have the came geometry (NAME = glass + came).
#declare Came_Geometry = (Quality > 0 | View > 0);
#macro Window(Whole, Glass_Only)
  #if (Came_Geometry) object { Whole } #else object { Glass_Only } #end
#end
object { Window(NaveLancet, NaveLancet_Glass) transform T_Lancet Window_Photons() }
object { Window(NaveArch, NaveArch_Glass)     transform T_Arch   Window_Photons() }
object { Window(ApseLancet, ApseLancet_Glass) transform T_Apse   Window_Photons() }

// ---- Dusty air: visible coloured sun shafts (optional, Declare=Shafts=1;
// slow: every ray marches through the nave's air).
#if (Shafts)
  box { <-Half_W + 0.01, 0.01, Z_Back + 0.01>, <Half_W - 0.01, Wall_H + Half_W - 0.01, Z_Apse - 0.01>
    hollow
    texture { pigment { rgbt 1 } }
    interior { media {
      scattering { 1, rgb 0.006 extinction 0.2 }
      method 3 samples (Quality > 1 ? 20 : 8) intervals 1 jitter 0.3
    } }
    no_shadow no_radiosity
  }
#end

// ---- The building
// The openings: each window's own outline as a solid (SG_Opening, mm),
// placed by the window's transform, 2 m deep through the 0.7 m wall.
#declare Openings = union {
  object { SG_Opening("NaveLancet", 2000) transform T_Lancet }
  object { SG_Opening("NaveArch", 2000)   transform T_Arch }
  object { SG_Opening("ApseLancet", 2000) transform T_Apse }
}

// Walls: one solid shell minus the inner volume and the openings.
difference {
  box { <-Half_W - Wall_T, -0.5, Z_Back - Wall_T>, <Half_W + Wall_T, Wall_H, Z_Apse + Wall_T> }
  box { <-Half_W, 0, Z_Back>, <Half_W, Wall_H + 1, Z_Apse> }
  object { Openings }
  texture { CP_Stone }
}
// Barrel vault with transverse ribs over the pilasters.
difference {
  cylinder { <0, Wall_H, Z_Back - Wall_T>, <0, Wall_H, Z_Apse + Wall_T>, Half_W + Wall_T }
  cylinder { <0, Wall_H, Z_Back - 0.01>, <0, Wall_H, Z_Apse + 0.01>, Half_W }
  plane { y, Wall_H }
  texture { CP_Plain_Stone scale 1.5 }
}
// Vault end walls (the lunettes above the end walls).
intersection {
  cylinder { <0, Wall_H, Z_Apse>, <0, Wall_H, Z_Apse + Wall_T>, Half_W + 0.01 }
  plane { -y, -Wall_H }
  texture { CP_Stone }
}
intersection {
  cylinder { <0, Wall_H, Z_Back - Wall_T>, <0, Wall_H, Z_Back>, Half_W + 0.01 }
  plane { -y, -Wall_H }
  texture { CP_Stone }
}
#declare Bay_Z = array[5] { -6.0, -2.0, 2.2, 7.5, 12.6 }
#for (K, 0, 4)
  #if (Bay_Z[K] < Z_Apse - 0.5)
    // Pilasters on both walls and a rib across the vault.
    union {
      box { <-Half_W - 0.01, 0, Bay_Z[K] - 0.3>, <-Half_W + 0.28, Wall_H, Bay_Z[K] + 0.3> }
      box { < Half_W + 0.01, 0, Bay_Z[K] - 0.3>, < Half_W - 0.28, Wall_H, Bay_Z[K] + 0.3> }
      box { <-Half_W - 0.01, 0, Bay_Z[K] - 0.38>, <-Half_W + 0.34, 0.45, Bay_Z[K] + 0.38> }
      box { < Half_W + 0.01, 0, Bay_Z[K] - 0.38>, < Half_W - 0.34, 0.45, Bay_Z[K] + 0.38> }
      intersection {
        difference {
          cylinder { <0, Wall_H, Bay_Z[K] - 0.26>, <0, Wall_H, Bay_Z[K] + 0.26>, Half_W + 0.05 }
          cylinder { <0, Wall_H, Bay_Z[K] - 0.3>,  <0, Wall_H, Bay_Z[K] + 0.3>,  Half_W - 0.26 }
        }
        plane { -y, -Wall_H }
      }
      texture { CP_Plain_Stone }
    }
  #end
#end
// A cornice along both walls at the springing line.
union {
  box { <-Half_W - 0.01, Wall_H - 0.25, Z_Back>, <-Half_W + 0.2, Wall_H, Z_Apse> }
  box { < Half_W + 0.01, Wall_H - 0.25, Z_Back>, < Half_W - 0.2, Wall_H, Z_Apse> }
  texture { CP_Plain_Stone }
}
// Floor.
box { <-Half_W - 0.1, -0.2, Z_Back - 0.1>, <Half_W + 0.1, 0, Z_Apse + 0.1> texture { CP_Floor } }
// Altar under the apse window: two steps and a stone block with a cloth.
union {
  box { <-2.4, 0, Z_Apse - 2.6>, <2.4, 0.16, Z_Apse> }
  box { <-2.0, 0.16, Z_Apse - 2.2>, <2.0, 0.32, Z_Apse> }
  box { <-1.1, 0.32, Z_Apse - 1.6>, <1.1, 1.3, Z_Apse - 0.8> }
  texture { CP_Plain_Stone }
}
box { <-1.15, 1.3, Z_Apse - 1.65>, <1.15, 1.33, Z_Apse - 0.75>
  texture { pigment { rgb <0.82, 0.80, 0.74> } finish { diffuse 0.8 } } }
box { <-0.5, 0.55, Z_Apse - 1.66>, <0.5, 1.32, Z_Apse - 1.64>
  texture { pigment { rgb <0.45, 0.05, 0.06> } finish { diffuse 0.8 } } }

// ---- Pews in the far half of the nave (left rows in the arch window's sun)
#for (K, 0, 5)
  // Facing the altar (+z).
  object { CP_Pew(2.8) rotate y * 180 translate <-4.55 + 2.8, 0, 7.1 + K * 0.95> }
  object { CP_Pew(2.8) rotate y * 180 translate < 1.75 + 2.8, 0, 7.1 + K * 0.95> }
#end

// ---- The table: marble frame and legs, a stained-glass top without lead
#declare Table_C   = <0.2, 0, 2.6>;
#declare Table_Top = 0.90;
#declare Top_W = TableTop_Width * Mm;
#declare Top_D = TableTop_Height * Mm;
#declare Frame = 0.09;
// The ellipsoid: radii and centre; it stands in a hole of the glass top.
#declare Globe_R = <0.27, 0.42, 0.27>;
#declare Globe_Y = Table_Top + 0.06;
#declare Globe_ThetaMax = radians(148);
#declare Hole_R = Globe_R.x * sqrt(1 - pow((Table_Top - Globe_Y) / Globe_R.y, 2)) + 0.012;
// The ellipsoid as a surface of revolution about its centre (apex at +y).
#declare Globe_Surface = SG_Revolution(SG_Profile_Ellipsoid(Globe_R.y, Globe_ThetaMax, (Quality > 1 ? 72 : 48)),
                                       Globe_R.x, Globe_R.z);

union {
  // Glass top: the window as one polygon (rect outline) with its texture,
  // face up, minus the hole for the ellipsoid.
  difference {
    polygon { 5, <0, 0>, <TableTop_Width, 0>, <TableTop_Width, TableTop_Height>, <0, TableTop_Height>, <0, 0>
      texture { TableTop_Texture }
      scale Mm rotate x * 90 translate <-Top_W / 2, 0, -Top_D / 2> }
    cylinder { <0, -0.1, 0>, <0, 0.1, 0>, Hole_R - 0.004 }
    translate y * Table_Top
  }
  // A white marble slab just under the glass: light crosses the glass, is
  // scattered by the slab and crosses the glass again, so the lead-free
  // top reads as bright stained glass rather than a dark hole.
  difference {
    box { <-Top_W / 2, Table_Top - 0.05, -Top_D / 2>, <Top_W / 2, Table_Top - 0.004, Top_D / 2> }
    cylinder { <0, Table_Top - 0.1, 0>, <0, Table_Top + 0.1, 0>, Hole_R }
    texture { CP_Marble_Light scale 0.5 }
  }
  // Marble frame round the glass and a marble ring round the hole.
  difference {
    box { <-Top_W / 2 - Frame, Table_Top - 0.06, -Top_D / 2 - Frame>, <Top_W / 2 + Frame, Table_Top + 0.012, Top_D / 2 + Frame> }
    box { <-Top_W / 2, Table_Top - 0.1, -Top_D / 2>, <Top_W / 2, Table_Top + 0.1, Top_D / 2> }
    texture { CP_Marble_Light }
  }
  difference {
    cylinder { <0, Table_Top - 0.02, 0>, <0, Table_Top + 0.01, 0>, Hole_R + 0.035 }
    cylinder { <0, Table_Top - 0.1, 0>, <0, Table_Top + 0.1, 0>, Hole_R }
    texture { CP_Brass }
  }
  // Four turned legs.
  #for (I, 0, 1)
    #for (J, 0, 1)
      #local P = <(I - 0.5) * (Top_W + Frame), 0, (J - 0.5) * (Top_D + Frame)>;
      union {
        cylinder { P + y * 0.0, P + y * 0.06, 0.075 }
        cone { P + y * 0.06, 0.055, P + y * (Table_Top - 0.12), 0.038 }
        torus { 0.048, 0.014 translate P + y * 0.2 }
        torus { 0.042, 0.012 translate P + y * (Table_Top - 0.14) }
        cylinder { P + y * (Table_Top - 0.12), P + y * (Table_Top - 0.06), 0.055 }
        texture { CP_Marble_Light }
      }
    #end
  #end
  // Central pedestal and the brass cup that holds the ellipsoid's lower pole.
  union {
    cylinder { <0, 0, 0>, <0, 0.05, 0>, 0.22 }
    cone { <0, 0.05, 0>, 0.12, <0, Globe_Y - Globe_R.y * 0.9, 0>, 0.06 }
    texture { CP_Marble_Light }
  }
  intersection {
    sphere { 0, 1 scale Globe_R * 1.012 }
    plane { y, Globe_R.y * cos(Globe_ThetaMax) + 0.012 }
    translate y * Globe_Y
    texture { CP_Brass }
  }
  // The stained-glass ellipsoid: one rose window wrapped seamlessly, its
  // centre at the top pole and its rim hidden in the brass cup; its glass
  // pieces and lead came follow the surface (Globe_On_Surface).
  object {
    Globe_On_Surface(Globe_Surface)
    rotate y * 35
    translate y * Globe_Y
  }
  translate Table_C
}
// The ellipsoid is also a lamp: a small bulb inside throws its cells on
// the table, the floor and the walls.
#declare Bulb_P = Table_C + y * (Globe_Y + 0.08);
light_source {
  Bulb_P
  rgb <1.0, 0.85, 0.62> * 0.9
  fade_distance 1.1 fade_power 2
  media_interaction off
}
// The frosted bulb that makes the glass glow (seen through the glass; it
// neither blocks the bulb's light nor feeds radiosity).
intersection {
  sphere { 0, 1 scale Globe_R * 0.93 }
  plane { -y, -(Globe_R.y * cos(Globe_ThetaMax) + 0.02) }
  translate Table_C + y * Globe_Y
  // Brighter where it faces the viewer (aoi 1), dimmer towards the rim
  // (aoi 0.5), so the glowing ellipsoid reads as round.
  texture {
    aoi
    texture_map {
      [0.5 pigment { rgb <1, 0.80, 0.55> } finish { ambient 0 diffuse 0 emission 0.12 }]
      [1.0 pigment { rgb <1, 0.90, 0.74> } finish { ambient 0 diffuse 0 emission 1.0 }]
    }
  }
  no_shadow no_radiosity
}

// ---- The candle: a point light with shadows next to the table
#declare Candle_P = Table_C + <1.25, 0, -0.55>;
#declare Candle_H = 1.45;
object { CP_Candle_Stand(Candle_H) translate Candle_P }
light_source {
  Candle_P + y * (Candle_H + 0.03)
  rgb <1.0, 0.62, 0.28> * 2.2
  fade_distance 0.9 fade_power 2
  media_interaction off
  #if (Quality > 1)
    area_light x * 0.03, z * 0.03, 3, 3 adaptive 1 jitter circular orient
  #end
}
