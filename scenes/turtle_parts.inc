// turtle_parts.inc: the turtle of scenes/turtle.pov, modelled from POV-Ray
// primitives (no downloaded model). Metres, y up, head towards -x, the
// shell's rim ellipse centred on the y axis.
//
// Contents:
//   TP_Skin, TP_Plastron_Tex, TP_Rim_Tex   textures
//   TP_Shell_A, TP_Shell_B, TP_Shell_C     shell semi-axes (x, z) and height
//   TP_Shell_Pw                            shell profile exponent (SG_Dome_Mesh)
//   TP_Rim_Y                               height of the shell's rim above the ground
//   TP_Body                                head, neck, legs, tail and plastron (no shell)
//   TP_Rim                                 the shell's rim band (came-coloured metal)

#ifndef(TP_Parts_Inc_Temp)
#declare TP_Parts_Inc_Temp = version;
#version 3.7;

#declare TP_Shell_A = 0.50;
#declare TP_Shell_B = 0.39;
#declare TP_Shell_C = 0.30;
#declare TP_Shell_Pw = 0.42;
#declare TP_Rim_Y = 0.13;

// ---- Textures
// Scaly skin: olive-green with darker seams between crackle scales.
#declare TP_Skin = texture {
  pigment {
    crackle
    color_map {
      [0.00 rgb <0.10, 0.12, 0.05>]
      [0.06 rgb <0.22, 0.26, 0.11>]
      [0.25 rgb <0.36, 0.39, 0.18>]
      [1.00 rgb <0.48, 0.47, 0.25>]
    }
    scale 0.009
  }
  normal { crackle 0.6 scale 0.009 }
  finish { ambient 0.04 diffuse 0.7 specular 0.35 roughness 0.02 }
}
#declare TP_Plastron_Tex = texture {
  pigment { bozo color_map { [0 rgb <0.90, 0.84, 0.66>] [1 rgb <0.80, 0.72, 0.52>] } scale 0.04 }
  finish { ambient 0.04 diffuse 0.7 specular 0.2 roughness 0.05 }
}
#declare TP_Rim_Tex = texture {
  pigment { rgb <0.09, 0.085, 0.08> }
  finish { ambient 0.03 diffuse 0.5 specular 0.6 roughness 0.015 reflection 0.05 }
}

// ---- Body parts
// A limb as a blob: shoulder, upper leg, foot; Dir is the horizontal
// direction of the limb (unit), Len its reach.
#macro TP_Leg(Root, Dir, Len, Fwd)
  #local Foot = Root + Dir * Len - y * (TP_Rim_Y - 0.03) + Fwd * 0.04;
  blob {
    threshold 0.5
    sphere { Root, 0.085, 1 }
    cylinder { Root, Root + Dir * Len * 0.6 - y * 0.05, 0.06, 1 }
    cylinder { Root + Dir * Len * 0.6 - y * 0.05, Foot, 0.05, 1 }
    sphere { Foot, 0.07, 1 scale <1, 0.55, 1> translate Foot * <0, 0.45, 0> }
    // Claws.
    sphere { Foot + Dir * 0.05 + Fwd * 0.03, 0.03, 0.7 }
    sphere { Foot + Dir * 0.055, 0.03, 0.7 }
    sphere { Foot + Dir * 0.05 - Fwd * 0.03, 0.03, 0.7 }
    texture { TP_Skin }
  }
#end

#declare TP_Head = union {
  blob {
    threshold 0.5
    // Neck from under the shell, then a skull tapering to a blunt beak.
    cylinder { <-0.30, TP_Rim_Y + 0.02, 0>, <-0.56, TP_Rim_Y + 0.085, 0>, 0.085, 1 }
    sphere { <0, 0, 0>, 0.11, 1 scale <1.25, 0.8, 0.85> translate <-0.60, TP_Rim_Y + 0.12, 0> }
    cylinder { <-0.62, TP_Rim_Y + 0.12, 0>, <-0.74, TP_Rim_Y + 0.10, 0>, 0.06, 0.9 }
    texture { TP_Skin }
  }
  // Eyes: dark, glossy, half sunk into the head (a blob's surface lies at
  // about 0.54 of its components' radii with threshold 0.5).
  #for (S, -1, 1, 2)
    sphere { <-0.645, TP_Rim_Y + 0.145, S * 0.036>, 0.012
      texture { pigment { rgb <0.02, 0.015, 0.01> }
                finish { ambient 0 diffuse 0.3 specular 0.8 roughness 0.002 reflection 0.04 } } }
  #end
}

#declare TP_Body = union {
  object { TP_Head }
  // Legs: front pair reaching forward, back pair backwards.
  TP_Leg(<-0.24, TP_Rim_Y, -0.22>, vnormalize(<-0.55, 0, -1>), 0.22,  x * -1)
  TP_Leg(<-0.24, TP_Rim_Y,  0.22>, vnormalize(<-0.55, 0,  1>), 0.22,  x * -1)
  TP_Leg(< 0.28, TP_Rim_Y, -0.20>, vnormalize(< 0.6, 0, -1>), 0.18,  x)
  TP_Leg(< 0.28, TP_Rim_Y,  0.20>, vnormalize(< 0.6, 0,  1>), 0.18,  x)
  // Tail.
  cone { <0.44, TP_Rim_Y, 0>, 0.045, <0.62, 0.04, 0.03>, 0.008 texture { TP_Skin } }
  // Plastron: the flat belly shell just under the rim.
  intersection {
    sphere { 0, 1 scale <TP_Shell_A * 0.97, 0.09, TP_Shell_B * 0.97> }
    plane { y, 0.01 }
    translate y * TP_Rim_Y
    texture { TP_Plastron_Tex }
  }
}

// The rim band where the glass dome meets the plastron.
#declare TP_Rim = torus { 1, 0.02
  scale <TP_Shell_A, 1, TP_Shell_B> translate y * TP_Rim_Y texture { TP_Rim_Tex } }

#version TP_Parts_Inc_Temp;
#end
