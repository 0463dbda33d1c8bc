// church_parts.inc: materials and props of scenes/church.pov (metres, y up).
//
// Contents:
//   CP_Stone, CP_Floor, CP_Marble, CP_Brass, CP_Iron   textures
//   CP_Candle_Stand(H)             iron torchere with a lit candle at height H
//   CP_Oak, CP_Pew(L)              dark oak, a pew of length L along x
//   CP_Flame                       emissive flame (no shadow, no light)
// (The windows' wall openings come from stainedglass.inc's SG_Opening.)

#ifndef(CP_Parts_Inc_Temp)
#declare CP_Parts_Inc_Temp = version;
#version 3.7;

// ---- Materials
#declare CP_Stone_Finish = finish { ambient 0.06 diffuse 0.72 specular 0.04 roughness 0.1 }
#declare CP_Stone = texture {
  pigment {
    brick
      pigment { rgb <0.46, 0.43, 0.38> }  // mortar
      pigment {
        granite
        color_map {
          [0.0 rgb <0.80, 0.73, 0.60>]
          [0.5 rgb <0.74, 0.66, 0.53>]
          [1.0 rgb <0.66, 0.58, 0.46>]
        }
        scale 0.9
      }
    brick_size <0.9, 0.42, 0.9>
    mortar 0.018
  }
  normal { granite 0.12 scale 0.15 }
  finish { CP_Stone_Finish }
}
#declare CP_Plain_Stone = texture {
  pigment { granite color_map { [0 rgb <0.78, 0.71, 0.58>] [1 rgb <0.68, 0.60, 0.48>] } scale 0.7 }
  normal { granite 0.1 scale 0.15 }
  finish { CP_Stone_Finish }
}
#declare CP_Marble_Light = texture {
  pigment {
    marble turbulence 1.3 omega 0.6
    color_map {
      [0.00 rgb <0.86, 0.85, 0.82>]
      [0.70 rgb <0.80, 0.79, 0.76>]
      [0.90 rgb <0.55, 0.54, 0.55>]
      [1.00 rgb <0.40, 0.40, 0.44>]
    }
    scale 0.35 rotate <10, 35, 5>
  }
  finish { ambient 0.06 diffuse 0.65 specular 0.5 roughness 0.008 reflection { 0.02, 0.08 } }
}
#declare CP_Marble_Dark = texture {
  pigment {
    marble turbulence 1.1 omega 0.55
    color_map {
      [0.00 rgb <0.34, 0.14, 0.11>]
      [0.75 rgb <0.28, 0.11, 0.09>]
      [0.92 rgb <0.62, 0.52, 0.44>]
      [1.00 rgb <0.75, 0.68, 0.58>]
    }
    scale 0.3 rotate <0, -20, 15>
  }
  finish { ambient 0.06 diffuse 0.6 specular 0.5 roughness 0.008 reflection { 0.02, 0.08 } }
}
#declare CP_Marble = CP_Marble_Light;
// Floor: 0.75 m tiles, light and dark marble in a checker with thin joints.
#declare CP_Floor = texture {
  checker texture { CP_Marble_Light } texture { CP_Marble_Dark }
  scale 0.75
}
#declare CP_Brass = texture {
  pigment { rgb <0.62, 0.45, 0.20> }
  finish { ambient 0.04 diffuse 0.45 specular 0.7 roughness 0.01 metallic reflection { 0.25 metallic } }
}
#declare CP_Iron = texture {
  pigment { rgb <0.06, 0.055, 0.05> }
  finish { ambient 0.04 diffuse 0.5 specular 0.4 roughness 0.03 }
}

#declare CP_Oak = texture {
  pigment {
    wood turbulence 0.08 octaves 3
    color_map {
      [0.0 rgb <0.16, 0.08, 0.035>]
      [0.6 rgb <0.22, 0.115, 0.05>]
      [1.0 rgb <0.12, 0.06, 0.025>]
    }
    scale 0.03 rotate y * 90
  }
  finish { ambient 0.04 diffuse 0.6 specular 0.35 roughness 0.02 reflection 0.03 }
}

// ---- Props
// CP_Pew: an oak pew from x = 0 to L, its seat front at z = 0, the back
// towards +z (people face -z), standing on y = 0.
// Input: L (length, > 0.5 m).
// Output: an object.
#macro CP_Pew(L)
  #if (L <= 0.5) #error "CP_Pew: L must exceed 0.5 m" #end
  union {
    box { <0.04, 0.42, 0>, <L - 0.04, 0.46, 0.42> }                  // seat
    box { <0.04, 0.50, 0.40>, <L - 0.04, 0.92, 0.44> rotate x * -8 translate <0, -0.02, 0.08> }  // back
    box { <0.04, 0.08, 0.38>, <L - 0.04, 0.42, 0.40> }               // modesty board
    #for (E, 0, 1)
      // End panels with a rounded top.
      union {
        box { <0, 0, 0>, <0.04, 0.80, 0.52> }
        intersection {
          cylinder { <0, 0.80, 0.26>, <0.04, 0.80, 0.26>, 0.26 }
          box { <-0.01, 0.80, 0>, <0.05, 1.1, 0.52> }
        }
        translate x * E * (L - 0.04)
      }
    #end
    texture { CP_Oak }
  }
#end


#declare CP_Flame = union {
  sphere { 0, 1 scale <0.012, 0.03, 0.012> translate y * 0.028
    texture { pigment { rgbt <1, 0.7, 0.3, 0.3> } finish { ambient 0 diffuse 0 emission <3.2, 1.9, 0.7> } } }
  sphere { 0, 1 scale <0.006, 0.014, 0.006> translate y * 0.02
    texture { pigment { rgbt <1, 1, 1, 0.2> } finish { ambient 0 diffuse 0 emission <2.5, 2.6, 3.0> } } }
  no_shadow
  no_radiosity
}

// CP_Candle_Stand: a wrought-iron candle stand on the floor at the origin;
// the candle's wick is at height H (put the point light there).
// Input: H (wick height, > 0.4 m).
// Output: an object (the flame included).
#macro CP_Candle_Stand(H)
  #if (H <= 0.4) #error "CP_Candle_Stand: H must exceed 0.4 m" #end
  #local Dish = H - 0.2;
  union {
    union {
      // Three curled feet and a stem.
      #local K = 0;
      #while (K < 3)
        union {
          cylinder { <0, 0.08, 0>, <0.22, 0.012, 0>, 0.012 }
          sphere { <0.22, 0.012, 0>, 0.018 }
          rotate y * (120 * K + 30)
        }
        #local K = K + 1;
      #end
      cylinder { <0, 0.06, 0>, <0, Dish, 0>, 0.016 }
      sphere { <0, 0.09, 0>, 0.035 }
      sphere { <0, Dish * 0.55, 0>, 0.028 scale <1, 1.4, 1> translate y * 0 }
      // Drip dish.
      difference {
        cylinder { <0, Dish - 0.01, 0>, <0, Dish + 0.025, 0>, 0.11 }
        cylinder { <0, Dish + 0.005, 0>, <0, Dish + 0.05, 0>, 0.1 }
      }
      texture { CP_Iron }
    }
    // The candle, with a slightly worn top.
    cylinder { <0, Dish, 0>, <0, H - 0.01, 0>, 0.035
      texture {
        pigment { rgb <0.93, 0.88, 0.76> }
        finish { ambient 0.1 diffuse 0.7 specular 0.2 roughness 0.05 }
      }
      no_shadow
    }
    cylinder { <0, H - 0.012, 0>, <0, H + 0.004, 0>, 0.0015 pigment { rgb 0.02 } no_shadow }
    object { CP_Flame translate y * (H - 0.005) }
  }
#end

#version CP_Parts_Inc_Temp;
#end
