// studio.pov: the studio's standard view of one window, seen from the room
// with daylight behind it. The window is Pane.inc (the studio writes it with
// --name Pane); the camera frames it whatever its size.
// Quality (Declare=Quality=0|1 from draft.ini / preview.ini).
#version 3.7;
#ifndef(Quality) #declare Quality = 1; #end

global_settings { assumed_gamma 1.0 max_trace_level 12 }

#include "stainedglass.inc"
#include "Pane.inc"

#declare Win_W = Pane_Width / 1000;
#declare Win_H = Pane_Height / 1000;
#declare Win_Big = max(Win_W, Win_H);

// The window upright, bottom centre at the origin, cathedral glass surface.
object {
  SG_Place_Metres(union { object { Pane } SG_Surface(Pane_Outline, SG_N_Cathedral) }, Pane_Width, Pane_Height, <0, 0, 0>)
}

// Daylight behind: a bright panel just larger than the window, seen through
// the glass against a dark room, and a sun that throws the lead's shadow.
object { SG_Backlight(Win_W * 1.02, Win_H * 1.02, Win_Big * 0.05, 1.0) translate y * Win_H / 2 }
light_source { <0.3, 1.2, 3> * Win_Big, rgb <1.0, 0.96, 0.88> * 1.6 }
// A dim light from the room: the lead's soft highlight.
light_source { <-1.0, 1.2, -2.5> * Win_Big, rgb 0.3 shadowless }
background { rgb 0.015 }

// The window fills about 85% of the frame's height or width.
#declare Aspect = image_width / image_height;
#declare Half_Angle = 15;  // half the horizontal angle, degrees
#declare Tan_H = tan(radians(Half_Angle));
#declare Dist = max(Win_W / (0.85 * 2 * Tan_H), Win_H / (0.85 * 2 * Tan_H / Aspect));
camera {
  perspective
  location <0, Win_H / 2, -Dist>
  look_at <0, Win_H / 2, 0>
  right x * Aspect
  angle 2 * Half_Angle
}
