// glass_surfaces.inc: curved stained-glass surfaces that carry ONE glassgen
// window seamlessly (used by church.pov, turtle.pov and lamp.pov).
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
//   SG_Revolution(Profile, A, B)                            a surface of revolution
//   SG_Profile_Ellipsoid(Ry, ThetaMax, K), SG_Profile_Dome(C, Pw, K),
//   SG_Profile_Cone(Rt, Yt, Rb, Yb, K)                      meridian profiles for it
//   SG_Surface_Frame(Surf, U, V, P, N, Tr, Tp, Phi)         chart point -> point, frame
//   SG_Came_On_Surface(Surf, Vs, Ns, Fs, FNs, W, H)         a window's came on Surf
//   SG_Glass_On_Surface(Surf, GVs, GFs, W, H)               its glass pieces on Surf
//   SG_Revolution_Mesh(Surf, NRho, NPhi)                    smooth glass over Surf
//   SG_Meridians, SG_Mesh_Rings, SG_Mesh_Meridians          resolutions (declare first)
//   SG_Ellipsoid_Mesh(Rx, Ry, Rz, ThetaMax, NTheta, NPhi)  closed-top ellipsoid patch
//   SG_Dome_Mesh(A, B, C, Pw, NRho, NPhi)                   domed shell over an ellipse
//   SG_Uv_Texture(Win_Texture, Win_Width, Win_Height)       NAME_Texture in uv space
//   SG_Chart_Power                                          radial chart exponent (SG_*_Mesh)
//
// All meshes are built in SDL at parse time (no external model), with
// smooth normals; the apex is at +y.

#ifndef(SG_Surfaces_Inc_Temp)
#declare SG_Surfaces_Inc_Temp = version;
#version 3.7;

#ifdef(View_POV_Include_Stack)
  #debug "including glass_surfaces.inc\n"
#end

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

// ---- Windows with real came on a surface of revolution
//
// Why: painted lead on a curved surface is flat. Here the window's own came
// mesh and glass pieces (NAME_came.inc, flat, in the window's mm frame) are
// mapped vertex by vertex onto the surface: a point (x, y) of the window
// goes to the surface point P of the polar chart above (disk centre at the
// apex, chart radius = arc length along the meridian), a came vertex at
// height z goes to P - z * N along the surface normal N (the window's front,
// -z, becomes the outside). Shared vertices of the flat mesh map to the same
// point, so the curved came is as watertight as the flat one: no gaps at the
// joints; its cross-section stands normal to the surface. Each glass piece
// stays a fan of flat facets between its vertices, as a real piece of a
// Tiffany shade is flat glass; cells of 30-90 mm on a 0.3-1 m surface
// deviate from the smooth surface by about a millimetre.
//
// A surface of revolution is a meridian profile R(t), Y(t) (R the distance
// from the axis, scaled by A along x and by B along z; t from the apex,
// R = 0, to the rim), tabulated: SG_Revolution returns it as an array of
// arrays that SG_Surface_Frame and the NAME_On_Surface macro (NAME_came.inc)
// read. Profiles: SG_Profile_Ellipsoid (a cap of an ellipsoid or sphere),
// SG_Profile_Dome (the turtle's shell), SG_Profile_Cone (a cone or
// cylinder band under a flat top, for lamp shades); any other profile is
// two arrays.

// SG_Profile_Ellipsoid(Ry, ThetaMax, K): an ellipsoid cap (with A = Rx,
// B = Rz in SG_Revolution) from the top pole down to polar angle ThetaMax.
// Input: Ry (> 0), ThetaMax in (0, pi) radians, K (segments, >= 3).
// Output: array[2] { R, Y } of K + 1 profile points.
#macro SG_Profile_Ellipsoid(Ry, ThetaMax, K)
  #if (Ry <= 0 | ThetaMax <= 0 | ThetaMax >= pi | K < 3)
    #error "SG_Profile_Ellipsoid: need Ry > 0, 0 < ThetaMax < pi, K >= 3\n"
  #end
  #local Rp = array[K + 1];
  #local Yp = array[K + 1];
  #for (I, 0, K)
    #local Rp[I] = sin(ThetaMax * I / K);
    #local Yp[I] = Ry * cos(ThetaMax * I / K);
  #end
  array[2] { Rp, Yp }
#end

// SG_Profile_Dome(C, Pw, K): the profile of SG_Dome_Mesh, height
// C * (1 - r^2)^Pw at normalised radius r, rings closer towards the rim.
// Input: C (> 0), Pw in (0, 1], K (>= 3). Output: array[2] { R, Y }.
#macro SG_Profile_Dome(C, Pw, K)
  #if (C <= 0 | Pw <= 0 | Pw > 1 | K < 3)
    #error "SG_Profile_Dome: need C > 0, 0 < Pw <= 1, K >= 3\n"
  #end
  #local Rp = array[K + 1];
  #local Yp = array[K + 1];
  #for (I, 0, K)
    #local Rp[I] = sin(pi / 2 * I / K);
    #local Yp[I] = C * pow(max(1 - Rp[I] * Rp[I], 0), Pw);
  #end
  array[2] { Rp, Yp }
#end

// SG_Profile_Cone(Rt, Yt, Rb, Yb, K): a flat top disk of radius Rt at
// height Yt, then a straight band (cone, or cylinder when Rt = Rb) down to
// radius Rb at height Yb. A lamp shade's band: its top disk is where the
// fitting goes.
// Input: 0 < Rt, 0 <= Rb, Yb < Yt, K (>= 6). Output: array[2] { R, Y }.
#macro SG_Profile_Cone(Rt, Yt, Rb, Yb, K)
  #if (Rt <= 0 | Rb < 0 | Yb >= Yt | K < 6)
    #error "SG_Profile_Cone: need Rt > 0, Rb >= 0, Yb < Yt, K >= 6\n"
  #end
  #local Slant = vlength(<Rb - Rt, Yb - Yt>);
  #local Kt = max(2, min(K - 3, int(K * Rt / (Rt + Slant) + 0.5)));
  #local Rp = array[K + 1];
  #local Yp = array[K + 1];
  #for (I, 0, K)
    #if (I <= Kt)
      #local Rp[I] = Rt * I / Kt;
      #local Yp[I] = Yt;
    #else
      #local Rp[I] = Rt + (Rb - Rt) * (I - Kt) / (K - Kt);
      #local Yp[I] = Yt + (Yb - Yt) * (I - Kt) / (K - Kt);
    #end
  #end
  array[2] { Rp, Yp }
#end

// SG_Revolution(Profile, A, B): a surface of revolution, its meridians
// stretched by A along x and B along z (A = B: round).
// Input: Profile, array[2] { R, Y } (K + 1 >= 4 points, R[0] = 0: the apex
//        on the axis; SG_Profile_*), A, B (> 0).
// Output: the surface as an array for SG_Surface_Frame / NAME_On_Surface.
#macro SG_Revolution(Profile, A, B)
  #local Rp = Profile[0];
  #local Yp = Profile[1];
  #local K = dimension_size(Rp, 1) - 1;
  #if (K < 3 | dimension_size(Yp, 1) != K + 1 | A <= 0 | B <= 0)
    #error "SG_Revolution: need a profile of >= 4 points (R and Y of the same size), A, B > 0\n"
  #end
  #if (Rp[0] != 0)
    #error "SG_Revolution: the profile must start on the axis (R[0] = 0)\n"
  #end
  // Profile tangents by central differences; horizontal at the apex, so
  // the surface is smooth there.
  #local DR = array[K + 1];
  #local DY = array[K + 1];
  #for (I, 0, K)
    #local I0 = max(I - 1, 0);
    #local I1 = min(I + 1, K);
    #local DR[I] = (Rp[I1] - Rp[I0]) / (I1 - I0);
    #local DY[I] = (I = 0 ? 0 : (Yp[I1] - Yp[I0]) / (I1 - I0));
  #end
  // Arc length from the apex along SG_Meridians meridians (the last one
  // repeats the first, so the chart closes without a seam).
  #local NP = SG_Meridians;
  #local S = array[NP + 1];
  #local Mean = 0;
  #for (J, 0, NP)
    #local Phi = 2 * pi * J / NP;
    #local E2 = pow(A * cos(Phi), 2) + pow(B * sin(Phi), 2);
    #local T = array[K + 1];
    #local T[0] = 0;
    #for (I, 1, K)
      #local T[I] = T[I - 1] + sqrt(pow(Rp[I] - Rp[I - 1], 2) * E2 + pow(Yp[I] - Yp[I - 1], 2));
    #end
    #local S[J] = T;
    #if (J < NP) #local Mean = Mean + T[K] / NP; #end
  #end
  array[6] { Rp, Yp, DR, DY, array[4] { A, B, Mean, K }, S }
#end
#ifndef(SG_Meridians) #declare SG_Meridians = 180; #end
// Rings and meridians of the smooth glass that NAME_On_Surface builds for a
// window with painted lead (SG_Revolution_Mesh).
#ifndef(SG_Mesh_Rings) #declare SG_Mesh_Rings = 48; #end
#ifndef(SG_Mesh_Meridians) #declare SG_Mesh_Meridians = 192; #end

// SG_Surface_Frame(Surf, U, V, P, N, Tr, Tp, Phi)
// Input:  Surf (SG_Revolution), U, V the chart point (the window's x / W,
//         y / H; the disk of radius 0.5 round <0.5, 0.5> covers the surface).
// Output (into the identifiers passed, which must exist): P the surface
//         point, N its unit normal (outwards), Tr the unit tangent along the
//         meridian (away from the apex), Tp the unit tangent along the
//         parallel, Phi the chart angle (radians).
#macro SG_Surface_Frame(Surf, U, V, P, N, Tr, Tp, Phi)
  // Surf's parts are read in place: `#local X = Surf[k]` would copy arrays.
  #local K = Surf[4][3];
  #local NP = dimension_size(Surf[5], 1) - 1;
  #local X = U - 0.5;
  #local Z = V - 0.5;
  #local Rho = sqrt(X * X + Z * Z);
  // (`? :` evaluates both branches, and atan2(0, 0) is an error.)
  #if (Rho > 0) #local Ph = atan2(Z, X); #else #local Ph = 0; #end
  #if (Ph < 0) #local Ph = Ph + 2 * pi; #end
  #local F = min(Rho / 0.5, 1);
  #local Jf = Ph / (2 * pi) * NP;
  #local J0 = min(floor(Jf), NP - 1);
  #local W = Jf - J0;
  // Fractional profile index of arc fraction F on meridians J0 and J0 + 1,
  // blended by the angle between them.
  #local Tf = 0;
  #for (J, J0, J0 + 1)
    #local Sv = F * Surf[5][J][K];
    #local Lo = 0;
    #local Hi = K;
    #while (Hi - Lo > 1)
      #local Mid = floor((Lo + Hi) / 2);
      #if (Surf[5][J][Mid] <= Sv) #local Lo = Mid; #else #local Hi = Mid; #end
    #end
    #local D = Surf[5][J][Hi] - Surf[5][J][Lo];
    #local Tj = Lo + (D > 0 ? min(1, max(0, (Sv - Surf[5][J][Lo]) / D)) : 0);
    #local Tf = Tf + (J = J0 ? 1 - W : W) * Tj;
  #end
  #local I = min(floor(Tf), K - 1);
  #local Fr = Tf - I;
  #local Rv = Surf[0][I] + Fr * (Surf[0][I + 1] - Surf[0][I]);
  #local Yv = Surf[1][I] + Fr * (Surf[1][I + 1] - Surf[1][I]);
  #local Dr = Surf[2][I] + Fr * (Surf[2][I + 1] - Surf[2][I]);
  #local Dy = Surf[3][I] + Fr * (Surf[3][I + 1] - Surf[3][I]);
  #local A = Surf[4][0];
  #local B = Surf[4][1];
  #local Cp = cos(Ph);
  #local Sp = sin(Ph);
  #declare P = <A * Rv * Cp, Yv, B * Rv * Sp>;
  #declare N = vnormalize(<-B * Dy * Cp, A * B * Dr, -A * Dy * Sp>);
  #declare Tr = vnormalize(<A * Dr * Cp, Dy, B * Dr * Sp>);
  #declare Tp = vnormalize(<-A * Sp, 0, B * Cp>);
  #declare Phi = Ph;
#end

// SG_Surface_Scale(Surf, W): scene units per millimetre of a window of
// width W mm on Surf (mean meridian length over the disk's radius W / 2);
// came heights are scaled by it.
#macro SG_Surface_Scale(Surf, W) (Surf[4][2] / (W / 2)) #end

// SG_Came_On_Surface(Surf, Vs, Ns, Fs, FNs, W, H)
// Input:  Surf (SG_Revolution); the flat came mesh of a window (NAME_came.inc:
//         Vs vertices <x, y, z> mm, Ns normals, Fs and FNs the vertex and
//         normal indices of each triangle); W, H the window's size (mm).
// Output: a mesh2 of the came on the surface (no texture).
#macro SG_Came_On_Surface(Surf, Vs, Ns, Fs, FNs, W, H)
  #local NV = dimension_size(Vs, 1);
  #local NF = dimension_size(Fs, 1);
  #local Sc = SG_Surface_Scale(Surf, W);
  // Per vertex: its point and where the window's x, y and z axes go there
  // (x, y of the chart turned into the meridian and parallel directions,
  // z against the surface normal).
  #local MP = array[NV];
  #local BX = array[NV];
  #local BY = array[NV];
  #local BZ = array[NV];
  #local P = 0; #local N = 0; #local Tr = 0; #local Tp = 0; #local Phi = 0;
  #for (I, 0, NV - 1)
    #local Q = Vs[I];
    // The came's points come in front/back pairs over one (x, y): the frame
    // there is computed once (the same numbers, half the parse time).
    #if (I > 0 & Q.x = Vs[max(I - 1, 0)].x & Q.y = Vs[max(I - 1, 0)].y)
      #local BX[I] = BX[I - 1];
      #local BY[I] = BY[I - 1];
      #local BZ[I] = BZ[I - 1];
    #else
      SG_Surface_Frame(Surf, Q.x / W, Q.y / H, P, N, Tr, Tp, Phi)
      #local BX[I] = cos(Phi) * Tr - sin(Phi) * Tp;
      #local BY[I] = sin(Phi) * Tr + cos(Phi) * Tp;
      #local BZ[I] = -N;
    #end
    #local MP[I] = P - Q.z * Sc * N;
  #end
  mesh2 {
    vertex_vectors { NV, #for (I, 0, NV - 1) MP[I], #end }
    // One normal per triangle corner: the flat normal in that vertex's frame.
    normal_vectors { 3 * NF,
      #for (F, 0, NF - 1)
        #local Fv = Fs[F];
        #local Fn = FNs[F];
        #local Na = Ns[Fn.x]; #local Nb = Ns[Fn.y]; #local Nc = Ns[Fn.z];
        vnormalize(Na.x * BX[Fv.x] + Na.y * BY[Fv.x] + Na.z * BZ[Fv.x]),
        vnormalize(Nb.x * BX[Fv.y] + Nb.y * BY[Fv.y] + Nb.z * BZ[Fv.y]),
        vnormalize(Nc.x * BX[Fv.z] + Nc.y * BY[Fv.z] + Nc.z * BZ[Fv.z]),
      #end
    }
    face_indices { NF, #for (F, 0, NF - 1) Fs[F], #end }
    normal_indices { NF, #for (F, 0, NF - 1) <3 * F, 3 * F + 1, 3 * F + 2>, #end }
  }
#end

// SG_Glass_On_Surface(Surf, GVs, GFs, W, H)
// Input:  Surf; the glass pieces of a window (NAME_came.inc: GVs vertices
//         <x, y> mm, GFs triangles); W, H its size (mm).
// Output: a mesh2 of the pieces on the surface, with the window's uv
//         coordinates: add `uv_mapping SG_Uv_Texture(NAME_Texture, W, H)`.
#macro SG_Glass_On_Surface(Surf, GVs, GFs, W, H)
  #local NV = dimension_size(GVs, 1);
  #local MP = array[NV];
  #local MN = array[NV];
  #local P = 0; #local N = 0; #local Tr = 0; #local Tp = 0; #local Phi = 0;
  #for (I, 0, NV - 1)
    SG_Surface_Frame(Surf, GVs[I].u / W, GVs[I].v / H, P, N, Tr, Tp, Phi)
    #local MP[I] = P;
    #local MN[I] = N;
  #end
  mesh2 {
    vertex_vectors { NV, #for (I, 0, NV - 1) MP[I], #end }
    normal_vectors { NV, #for (I, 0, NV - 1) MN[I], #end }
    uv_vectors { NV, #for (I, 0, NV - 1) <GVs[I].u / W, GVs[I].v / H>, #end }
    face_indices { dimension_size(GFs, 1), #for (F, 0, dimension_size(GFs, 1) - 1) GFs[F], #end }
  }
#end

// SG_Revolution_Mesh(Surf, NRho, NPhi)
// Input:  Surf (SG_Revolution); NRho rings and NPhi meridians (>= 3).
// Output: a smooth mesh2 of the whole surface with the same chart as uv
//         coordinates (the disk of radius 0.5 round <0.5, 0.5>): glass for
//         painted lead (`uv_mapping SG_Uv_Texture(NAME_Texture, W, H)`), or
//         an inner glowing shell under a window made with NAME_On_Surface.
#macro SG_Revolution_Mesh(Surf, NRho, NPhi)
  #if (NRho < 3 | NPhi < 3)
    #error "SG_Revolution_Mesh: need NRho, NPhi >= 3\n"
  #end
  #local NR = int(NRho);
  #local NP = int(NPhi);
  #local NV = 1 + NR * NP;
  #local MP = array[NV];
  #local MN = array[NV];
  #local MU = array[NV];
  #local P = 0; #local N = 0; #local Tr = 0; #local Tp = 0; #local Phi = 0;
  #for (I, 0, NR)
    #for (J, 0, (I = 0 ? 0 : NP - 1))
      #local K = (I = 0 ? 0 : 1 + (I - 1) * NP + J);
      #local Uv = <0.5, 0.5> + 0.5 * I / NR * <cos(2 * pi * J / NP), sin(2 * pi * J / NP)>;
      SG_Surface_Frame(Surf, Uv.u, Uv.v, P, N, Tr, Tp, Phi)
      #local MP[K] = P;
      #local MN[K] = N;
      #local MU[K] = Uv;
    #end
  #end
  mesh2 {
    vertex_vectors { NV, #for (K, 0, NV - 1) MP[K], #end }
    normal_vectors { NV, #for (K, 0, NV - 1) MN[K], #end }
    uv_vectors { NV, #for (K, 0, NV - 1) MU[K], #end }
    face_indices {
      NP + 2 * NP * (NR - 1)
      #for (J, 0, NP - 1) , <0, 1 + J, 1 + mod(J + 1, NP)> #end
      #for (I, 1, NR - 1)
        #for (J, 0, NP - 1)
          #local A0 = 1 + (I - 1) * NP + J;
          #local A1 = 1 + (I - 1) * NP + mod(J + 1, NP);
          , <A0, A0 + NP, A1 + NP>, <A0, A1 + NP, A1>
        #end
      #end
    }
  }
#end

#version SG_Surfaces_Inc_Temp;
#end
