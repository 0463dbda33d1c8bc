// crackle.pov: what a POV-Ray user writes instead of glassgen, for the
// bench (report section 5): the crackle anchor scaled to the
// bench pane: crackle solid cells and a crackle F2-F1 border on one box.
//
// Input (Declare=NAME=VALUE on the command line; defaults below):
//   Pane_W, Pane_H  pane size, mm (the box covers x in [0, W], y in [0, H])
//   Cell            crackle cell size, mm (one nucleus per Cell^3 pattern cube,
//                   z stretched 1000x so the pane is a 2-D-ish slice)
//   Lead_T          F2-F1 threshold in cells for the lead line
//   Ours            0: crackle; 1: glassgen's Window_Pigment from Window.inc
//                   on the same box, same finish and interior
//   Measure         0: lit scene (for timing); 1: flat, orthographic, front-on
//                   (pixel colour = pigment colour, for the lead-width tool)
// Output: an image of the pane; render e.g.
//   povray +Icrackle.pov +Ocrackle.png +W600 +H900 -A -D Declare=Measure=1
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 8 }

#ifndef(Pane_W) #declare Pane_W = 600; #end
#ifndef(Pane_H) #declare Pane_H = 900; #end
#ifndef(Cell)   #declare Cell = 50; #end
#ifndef(Lead_T) #declare Lead_T = 0.115; #end
#ifndef(Ours)   #declare Ours = 0; #end
#ifndef(Measure) #declare Measure = 0; #end

#if (Ours)
  #include "Window.inc"
  #declare Pane_Pigment = pigment { Window_Pigment }
#else
  #declare Cells = pigment { crackle solid
    color_map {
      [0.00 rgbf <0.85, 0.20, 0.20, 0.6>]
      [0.20 rgbf <0.95, 0.65, 0.15, 0.6>]
      [0.35 rgbf <0.90, 0.90, 0.30, 0.6>]
      [0.50 rgbf <0.30, 0.75, 0.35, 0.6>]
      [0.65 rgbf <0.25, 0.55, 0.90, 0.6>]
      [0.80 rgbf <0.55, 0.35, 0.85, 0.6>]
      [1.00 rgbf <0.85, 0.35, 0.65, 0.6>] } }
  #declare Pane_Pigment = pigment { crackle form <-1, 1, 0>
    pigment_map { [0.0 rgb 0.03] [Lead_T rgb 0.03] [Lead_T + 0.01 Cells] [1 Cells] }
    scale <Cell, Cell, 1000 * Cell> }
#end

#if (Measure)
  camera { orthographic location <Pane_W / 2, Pane_H / 2, -1000>
           right Pane_W * x up Pane_H * y look_at <Pane_W / 2, Pane_H / 2, 0> }
  background { rgb 1 }
  box { <0, 0, 0>, <Pane_W, Pane_H, 3>
    texture { pigment { Pane_Pigment } finish { ambient 1 diffuse 0 } } }
#else
  camera { location <Pane_W / 2, Pane_H / 2, -1.9 * Pane_H>
           right x * image_width / image_height look_at <Pane_W / 2, Pane_H / 2, 0> angle 35 }
  background { rgb <0.75, 0.85, 1.0> }
  light_source { <Pane_W / 2 - 800, Pane_H + 600, -2500> rgb 0.8 }
  box { <0, 0, 0>, <Pane_W, Pane_H, 3>
    texture { pigment { Pane_Pigment } finish { specular 0.3 } }
    interior { ior 1.5 } }
  plane { z, 400 pigment { rgb 0.9 } finish { diffuse 0.8 } }
#end
