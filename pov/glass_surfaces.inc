// glass_surfaces.inc: curved stained-glass surfaces that carry ONE glassgen
// window seamlessly (used by church.pov and turtle.pov).
//
// Why: a closed or domed surface has no seam-free rectangular (u,v) chart,
// so a window mapped with POV-Ray's spherical map or per-part coordinates
// shows mismatched cells where the coordinates meet. Here the pattern is a
// glassgen *rose* window (a disk) and every surface is built as a mesh2
// whose uv coordinates are a polar chart of that disk: the apex of the
// surface is the disk centre, a meridian at angle Phi is the disk radius at
// angle Phi, and the distance along the meridian sets the disk radius. The
// chart is continuous in Phi (cos/sin are periodic and the vertices of
// Phi = 0 and Phi = 2 pi are shared), so there is no seam anywhere. The
// disk rim lands on the surface rim (turtle shell) or on a small cap
// around the far pole that a metal fitting covers (ellipsoid).
//
// Contents:
//   SG_Ellipsoid_Mesh(Rx, Ry, Rz, ThetaMax, NTheta, NPhi)  closed-top ellipsoid patch
//   SG_Dome_Mesh(A, B, C, Pw, NRho, NPhi)                   domed shell over an ellipse
//   SG_Uv_Texture(Win_Texture, Win_Width, Win_Height)       NAME_Texture in uv space
//   SG_Chart_Scale                                          mm of window per scene unit
//
// All meshes are built in SDL at parse time (no external model), with
// smooth normals; the apex is at +y.

#ifndef(SG_Surfaces_Inc_Temp)
#declare SG_Surfaces_Inc_Temp = version;
#version 3.7;

// Radial profile of the chart: chart radius (S / L)^SG_Chart_Power for arc
// length S along a meridian of length L. With 1 (arc length) cells keep
// their size along the meridians and are squeezed across them by r / S
// (distance from the axis over arc length: 1 at the apex, about 0.5 on an
// ellipsoid's equator). A power p > 1 multiplies that ratio by p but makes
// the cells near the apex larger.
#ifndef(SG_Chart_Power) #declare SG_Chart_Power = 1.0; #end

// SG_Uv_Texture: a window's planar texture (x in [0, W], y in [0, H] mm)
// re-expressed for uv_mapping (u, v in [0, 1]).
// Input: Win_Texture (texture identifier), Win_Width, Win_Height (mm).
// Output: a texture to use after `uv_mapping` inside a mesh2.
#macro SG_Uv_Texture(Win_Texture, Win_Width, Win_Height)
  #if (Win_Width <= 0 | Win_Height <= 0)
    #error "SG_Uv_Texture: window width and height must be positive"
  #end
  texture { Win_Texture scale <1 / Win_Width, 1 / Win_Height, 1> }
#end

// SG_Ellipsoid_Mesh: the surface of the ellipsoid x^2/Rx^2 + y^2/Ry^2 +
// z^2/Rz^2 = 1 from its top pole (+y) down to polar angle ThetaMax, uv
// charted onto the unit disk centred at (0.5, 0.5) with radius 0.5: the
// top pole at the centre, ThetaMax on the rim. Arc length along each
// meridian (numerically integrated) sets the chart radius, so cells keep
// their size over the surface.
// Input: Rx, Ry, Rz (> 0), ThetaMax in (0, pi] radians, NTheta, NPhi
//        (rings and meridians, >= 3).
// Output: a mesh2 with uv_vectors (no texture: add `uv_mapping texture {...}`).
#macro SG_Ellipsoid_Mesh(Rx, Ry, Rz, ThetaMax, NTheta, NPhi)
  #if (Rx <= 0 | Ry <= 0 | Rz <= 0 | ThetaMax <= 0 | ThetaMax > pi | NTheta < 3 | NPhi < 3)
    #error "SG_Ellipsoid_Mesh: need Rx, Ry, Rz > 0, 0 < ThetaMax <= pi, NTheta, NPhi >= 3"
  #end
  #local NT = int(NTheta);
  #local NP = int(NPhi);
  // Arc length from the pole to each ring, per meridian.
  #local S = array[NP][NT + 1];
  #local J = 0;
  #while (J < NP)
    #local Phi = 2 * pi * J / NP;
    #local S[J][0] = 0;
    #local I = 1;
    #while (I <= NT)
      #local T0 = ThetaMax * (I - 1) / NT;
      #local T1 = ThetaMax * I / NT;
      #local P0 = <Rx * sin(T0) * cos(Phi), Ry * cos(T0), Rz * sin(T0) * sin(Phi)>;
      #local P1 = <Rx * sin(T1) * cos(Phi), Ry * cos(T1), Rz * sin(T1) * sin(Phi)>;
      #local S[J][I] = S[J][I - 1] + vlength(P1 - P0);
      #local I = I + 1;
    #end
    #local J = J + 1;
  #end
  mesh2 {
    vertex_vectors {
      1 + NT * NP, <0, Ry, 0>
      #local I = 1;
      #while (I <= NT)
        #local T = ThetaMax * I / NT;
        #local J = 0;
        #while (J < NP)
          #local Phi = 2 * pi * J / NP;
          , <Rx * sin(T) * cos(Phi), Ry * cos(T), Rz * sin(T) * sin(Phi)>
          #local J = J + 1;
        #end
        #local I = I + 1;
      #end
    }
    normal_vectors {
      1 + NT * NP, <0, 1, 0>
      #local I = 1;
      #while (I <= NT)
        #local T = ThetaMax * I / NT;
        #local J = 0;
        #while (J < NP)
          #local Phi = 2 * pi * J / NP;
          , vnormalize(<sin(T) * cos(Phi) / Rx, cos(T) / Ry, sin(T) * sin(Phi) / Rz>)
          #local J = J + 1;
        #end
        #local I = I + 1;
      #end
    }
    uv_vectors {
      1 + NT * NP, <0.5, 0.5>
      #local I = 1;
      #while (I <= NT)
        #local J = 0;
        #while (J < NP)
          #local Phi = 2 * pi * J / NP;
          #local Rho = 0.5 * pow(S[J][I] / S[J][NT], SG_Chart_Power);
          , <0.5 + Rho * cos(Phi), 0.5 + Rho * sin(Phi)>
          #local J = J + 1;
        #end
        #local I = I + 1;
      #end
    }
    face_indices {
      NP + 2 * NP * (NT - 1)
      #local J = 0;
      #while (J < NP)
        , <0, 1 + J, 1 + mod(J + 1, NP)>
        #local J = J + 1;
      #end
      #local I = 1;
      #while (I < NT)
        #local J = 0;
        #while (J < NP)
          #local A0 = 1 + (I - 1) * NP + J;
          #local A1 = 1 + (I - 1) * NP + mod(J + 1, NP);
          #local B0 = A0 + NP;
          #local B1 = A1 + NP;
          , <A0, B0, B1>, <A0, B1, A1>
          #local J = J + 1;
        #end
        #local I = I + 1;
      #end
    }
  }
#end

// SG_Dome_Mesh: a shell over the ellipse x^2/A^2 + z^2/B^2 <= 1 with
// height y = C * (1 - rho^2)^Pw at normalised radius rho (Pw = 0.5: a
// half-ellipsoid; smaller: flatter top, steeper rim), uv charted onto the
// unit disk like SG_Ellipsoid_Mesh (apex at the centre, rim on the rim,
// chart radius from arc length along each meridian).
// Input: A, B, C (> 0), Pw in (0, 1], NRho, NPhi (>= 3).
// Output: a mesh2 with uv_vectors, open at the rim (y = 0).
#macro SG_Dome_Mesh(A, B, C, Pw, NRho, NPhi)
  #if (A <= 0 | B <= 0 | C <= 0 | Pw <= 0 | Pw > 1 | NRho < 3 | NPhi < 3)
    #error "SG_Dome_Mesh: need A, B, C > 0, 0 < Pw <= 1, NRho, NPhi >= 3"
  #end
  #local NR = int(NRho);
  #local NP = int(NPhi);
  #local S = array[NP][NR + 1];
  #local Pt = array[NP][NR + 1];
  #local Nm = array[NP][NR + 1];
  #local J = 0;
  #while (J < NP)
    #local Phi = 2 * pi * J / NP;
    #local I = 0;
    #while (I <= NR)
      // Rings closer together towards the steep rim.
      #local R = sin(pi / 2 * I / NR);
      #local Q = max(1 - R * R, 0);
      #local Pt[J][I] = <A * R * cos(Phi), C * pow(Q, Pw), B * R * sin(Phi)>;
      // Normal of F(x, y, z) = y - C (1 - x^2/A^2 - z^2/B^2)^Pw.
      #if (Q > 1e-9)
        #local G = 2 * C * Pw * pow(Q, Pw - 1);
        #local Nm[J][I] = vnormalize(<G * R * cos(Phi) / A, 1, G * R * sin(Phi) / B>);
      #else
        #local Nm[J][I] = vnormalize(<cos(Phi) / A, 0, sin(Phi) / B>);
      #end
      #if (I = 0)
        #local S[J][0] = 0;
      #else
        #local S[J][I] = S[J][I - 1] + vlength(Pt[J][I] - Pt[J][I - 1]);
      #end
      #local I = I + 1;
    #end
    #local J = J + 1;
  #end
  mesh2 {
    vertex_vectors {
      1 + NR * NP, <0, C, 0>
      #local I = 1;
      #while (I <= NR)
        #local J = 0;
        #while (J < NP) , Pt[J][I] #local J = J + 1; #end
        #local I = I + 1;
      #end
    }
    normal_vectors {
      1 + NR * NP, <0, 1, 0>
      #local I = 1;
      #while (I <= NR)
        #local J = 0;
        #while (J < NP) , Nm[J][I] #local J = J + 1; #end
        #local I = I + 1;
      #end
    }
    uv_vectors {
      1 + NR * NP, <0.5, 0.5>
      #local I = 1;
      #while (I <= NR)
        #local J = 0;
        #while (J < NP)
          #local Phi = 2 * pi * J / NP;
          #local Rho = 0.5 * pow(S[J][I] / S[J][NR], SG_Chart_Power);
          , <0.5 + Rho * cos(Phi), 0.5 + Rho * sin(Phi)>
          #local J = J + 1;
        #end
        #local I = I + 1;
      #end
    }
    face_indices {
      NP + 2 * NP * (NR - 1)
      #local J = 0;
      #while (J < NP)
        , <0, 1 + J, 1 + mod(J + 1, NP)>
        #local J = J + 1;
      #end
      #local I = 1;
      #while (I < NR)
        #local J = 0;
        #while (J < NP)
          #local A0 = 1 + (I - 1) * NP + J;
          #local A1 = 1 + (I - 1) * NP + mod(J + 1, NP);
          #local B0 = A0 + NP;
          #local B1 = A1 + NP;
          , <A0, B0, B1>, <A0, B1, A1>
          #local J = J + 1;
        #end
        #local I = I + 1;
      #end
    }
  }
#end

#version SG_Surfaces_Inc_Temp;
#end
