`default_nettype none
// Three-element-model pipeline, stages (1)-(9) of Fig. 5 (docs/fixed-point.md
// section 3; C++: FixedEngineImpl::temBlock): one edge per clock, no stalls.
// Every register is a W-bit word with F fraction bits (lensq: LW bits with LF),
// stored by rheo_quantize with RND/OVF. The constants A, B, -c2, h (words and
// decimal points) come from the host. Vectors are packed {z, y, x}, component
// c at [W*c +: W]. Latency from i_valid to o_valid: SQRT_LAT + RECIP_LAT + 9
// + OUT_PAD clocks. SQRT_LAT and RECIP_LAT are the clocks given to the square
// root and the divider (at least their own latencies, (LW-1+2F-LF)/2 rounded
// up + 2 and 2F + 3: 18 and 19 for Q7.8); the default 33 and 32 are the
// paper's CORDIC and divider cores, the extra clocks are registers after each
// unit. OUT_PAD registers after stage (9) pad the rest (docs/rtl.md "Cycles").
module rheo_tem #(
  parameter integer W   = 16,
  parameter integer F   = 8,
  parameter integer LW  = 32,
  parameter integer LF  = 16,  // <= 2F
  parameter integer CW  = 16,  // constant words
  parameter integer SW  = 5,   // decimal point shifts
  parameter integer RND = 1,
  parameter integer OVF = 0,
  parameter integer TW  = 24,  // side-band tag (edge and vertex addresses)
  parameter integer SQRT_LAT  = 33,  // clocks of the square root, >= its own latency
  parameter integer RECIP_LAT = 32,  // clocks of the divider, >= its own latency
  parameter integer OUT_PAD   = 0    // registers after stage (9)
) (
  input  wire          i_clk,
  // one edge: endpoint states, Voigt extension u = l_v - L, tag
  input  wire          i_valid,
  input  wire [3*W-1:0] i_xa, i_xb, i_va, i_vb,
  input  wire [W-1:0]  i_u,
  input  wire [TW-1:0] i_tag,
  // constants: A, B, -c2, h (TEM), each a word and its fraction bits
  input  wire [CW-1:0] i_ca, i_cb, i_cc2, i_cht,
  input  wire [SW-1:0] i_wa, i_wb, i_wc2, i_wht,
  // result: F_k = f e (start node gets -F_k, end node +F_k) and next u
  output wire          o_valid,
  output wire [3*W-1:0] o_fe,
  output wire [W-1:0]  o_u,
  output wire [TW-1:0] o_tag
);
  localparam integer SQRT_NAT  = (LW - 1 + (2*F - LF) + ((LW - 1 + 2*F - LF) % 2)) / 2 + 2;
  localparam integer RECIP_NAT = 2*F + 3;
  localparam integer SLI = 2*F - LF;
  localparam [SW-1:0] SF = F[SW-1:0];
  localparam [SW-1:0] SL = SLI[SW-1:0];
  localparam integer BW = 1 + TW + W + 6*W;  // side band: valid, tag, u, xr, vr
  // The overflow flag of every register store, left unconnected as in the
  // paper's circuit (rtl/lint_waivers.vlt), named so a counter can be attached.
  wire [2:0] xr_ovf, vr_ovf, e_ovf, fe_ovf;
  wire       lensq_ovf, len_ovf, linv_ovf, dl_ovf, au_ovf, bdl_ovf, dlv_ovf, slip_ovf, f_ovf, du_ovf, un_ovf;

  // ---- (1), (2): relative position and velocity
  reg [3*W-1:0] xr_r, vr_r;
  reg [W-1:0]   u1_r;
  reg [TW-1:0]  tag1_r;
  reg           v1_r;
  wire [3*W-1:0] xr_d, vr_d;
  rheo_add #(.W(W), .N(3), .SUB(1), .SW(SW), .RND(RND), .OVF(OVF)) u_xr (
    .i_a(i_xb), .i_b(i_xa), .o_word(xr_d), .o_ovf(xr_ovf));
  rheo_add #(.W(W), .N(3), .SUB(1), .SW(SW), .RND(RND), .OVF(OVF)) u_vr (
    .i_a(i_vb), .i_b(i_va), .o_word(vr_d), .o_ovf(vr_ovf));
  always @(posedge i_clk) begin
    xr_r <= xr_d; vr_r <= vr_d; u1_r <= i_u; tag1_r <= i_tag; v1_r <= i_valid;
  end

  // ---- (3) squared length: x^2 + y^2 + z^2, 2W+2 bits, 2F fraction bits
  // Each product is W x W -> 2W bits (exact; one MULT18X18 for W <= 18), then
  // sign-extended and summed in 2W+2 bits.
  function [2*W+1:0] sq3;
    input [3*W-1:0] a, b;
    reg signed [W-1:0] a0, a1, a2, b0, b1, b2;
    reg signed [2*W-1:0] p0, p1, p2;
    begin
      a0 = a[W-1:0]; a1 = a[2*W-1:W]; a2 = a[3*W-1:2*W];
      b0 = b[W-1:0]; b1 = b[2*W-1:W]; b2 = b[3*W-1:2*W];
      p0 = a0 * b0; p1 = a1 * b1; p2 = a2 * b2;
      sq3 = {{2{p0[2*W-1]}}, p0} + {{2{p1[2*W-1]}}, p1} + {{2{p2[2*W-1]}}, p2};
    end
  endfunction
  wire [LW-1:0] lensq_d;
  rheo_quantize #(.IW(2*W+2), .OW(LW), .SW(SW), .RND(RND), .OVF(OVF)) u_qls (
    .i_value(sq3(xr_r, xr_r)), .i_shift(SL), .o_word(lensq_d), .o_ovf(lensq_ovf));
  reg [LW-1:0] lensq_r;
  always @(posedge i_clk) lensq_r <= lensq_d;
  wire [BW-1:0] band2;
  rheo_delay #(.WIDTH(BW), .DEPTH(1)) u_band2 (.i_clk(i_clk), .i_d({v1_r, tag1_r, u1_r, xr_r, vr_r}), .o_q(band2));

  // ---- (3) square root and divider: linv = 1 / sqrt(lensq)
  wire [W-1:0] len_u, len, linv_u, linv;
  rheo_sqrt #(.IW(LW), .OW(W), .ALIGN(2*F - LF), .RND(RND), .OVF(OVF)) u_sqrt (
    .i_clk(i_clk), .i_value(lensq_r), .o_root(len_u), .o_ovf(len_ovf));
  rheo_delay #(.WIDTH(W), .DEPTH(SQRT_LAT - SQRT_NAT)) u_sqrt_pad (.i_clk(i_clk), .i_d(len_u), .o_q(len));
  rheo_recip #(.IW(W), .FI(F), .FO(F), .OW(W), .RND(RND), .OVF(OVF)) u_recip (
    .i_clk(i_clk), .i_value(len), .o_quot(linv_u), .o_ovf(linv_ovf));
  rheo_delay #(.WIDTH(W), .DEPTH(RECIP_LAT - RECIP_NAT)) u_recip_pad (.i_clk(i_clk), .i_d(linv_u), .o_q(linv));
  wire [BW-1:0] band3;
  rheo_delay #(.WIDTH(BW), .DEPTH(SQRT_LAT + RECIP_LAT)) u_band3 (.i_clk(i_clk), .i_d(band2), .o_q(band3));
  wire          v3   = band3[BW-1];
  wire [TW-1:0] tag3 = band3[BW-2 -: TW];
  wire [W-1:0]  u3   = band3[6*W +: W];
  wire [3*W-1:0] xr3 = band3[3*W +: 3*W];
  wire [3*W-1:0] vr3 = band3[0 +: 3*W];

  // ---- (4) unit vector e = linv * x_rel; e, u, tag and valid travel
  // beside stages (5)-(9) in the side band sb (e at bit 0, u at 3W)
  localparam integer SBW = 1 + TW + W + 3*W;
  wire [3*W-1:0] e_d;
  rheo_scale #(.W(W), .SW(SW), .RND(RND), .OVF(OVF)) u_e (
    .i_s(linv), .i_v(xr3), .i_shift(SF), .o_word(e_d), .o_ovf(e_ovf));
  reg [SBW-1:0] sb4_r, sb5_r, sb6_r, sb7_r, sb8_r, sb9_r;
  reg [3*W-1:0] vr4_r;
  always @(posedge i_clk) begin
    sb4_r <= {v3, tag3, u3, e_d};
    vr4_r <= vr3;
    {sb9_r, sb8_r, sb7_r, sb6_r, sb5_r} <= {sb8_r, sb7_r, sb6_r, sb5_r, sb4_r};
  end
  wire [3*W-1:0] e4 = sb4_r[0 +: 3*W];
  wire [W-1:0]   u5 = sb5_r[3*W +: W];

  // ---- (5) dl/dt = e . v_rel
  wire [W-1:0] dl_d;
  rheo_quantize #(.IW(2*W+2), .OW(W), .SW(SW), .RND(RND), .OVF(OVF)) u_qdl (
    .i_value(sq3(e4, vr4_r)), .i_shift(SF), .o_word(dl_d), .o_ovf(dl_ovf));
  reg [W-1:0] dl5_r;
  always @(posedge i_clk) dl5_r <= dl_d;

  // ---- (6) A (l_v - L) and B dl/dt
  wire [W-1:0] au_d, bdl_d;
  rheo_cmul #(.XW(W), .CW(CW), .OW(W), .SW(SW), .RND(RND), .OVF(OVF)) u_au (
    .i_x(u5), .i_c(i_ca), .i_w(i_wa), .o_word(au_d), .o_ovf(au_ovf));
  rheo_cmul #(.XW(W), .CW(CW), .OW(W), .SW(SW), .RND(RND), .OVF(OVF)) u_bdl (
    .i_x(dl5_r), .i_c(i_cb), .i_w(i_wb), .o_word(bdl_d), .o_ovf(bdl_ovf));
  reg [W-1:0] au6_r, bdl6_r, dl6_r;
  always @(posedge i_clk) {au6_r, bdl6_r, dl6_r} <= {au_d, bdl_d, dl5_r};

  // ---- (6) dl_v/dt = A u + B dl/dt
  wire [W-1:0] dlv_d;
  rheo_add #(.W(W), .N(1), .SW(SW), .RND(RND), .OVF(OVF)) u_dlv (
    .i_a(au6_r), .i_b(bdl6_r), .o_word(dlv_d), .o_ovf(dlv_ovf));
  reg [W-1:0] dlv7_r, dl7_r;
  always @(posedge i_clk) {dlv7_r, dl7_r} <= {dlv_d, dl6_r};

  // ---- (7) slip = dl/dt - dl_v/dt
  wire [W-1:0] slip_d;
  rheo_add #(.W(W), .N(1), .SUB(1), .SW(SW), .RND(RND), .OVF(OVF)) u_slip (
    .i_a(dl7_r), .i_b(dlv7_r), .o_word(slip_d), .o_ovf(slip_ovf));
  reg [W-1:0] slip8_r, dlv8_r;
  always @(posedge i_clk) {slip8_r, dlv8_r} <= {slip_d, dlv7_r};

  // ---- (7) f = -c2 slip; (9) du = h dl_v/dt
  wire [W-1:0] f_d, du_d;
  rheo_cmul #(.XW(W), .CW(CW), .OW(W), .SW(SW), .RND(RND), .OVF(OVF)) u_f (
    .i_x(slip8_r), .i_c(i_cc2), .i_w(i_wc2), .o_word(f_d), .o_ovf(f_ovf));
  rheo_cmul #(.XW(W), .CW(CW), .OW(W), .SW(SW), .RND(RND), .OVF(OVF)) u_du (
    .i_x(dlv8_r), .i_c(i_cht), .i_w(i_wht), .o_word(du_d), .o_ovf(du_ovf));
  reg [W-1:0] f9_r, du9_r;
  always @(posedge i_clk) {f9_r, du9_r} <= {f_d, du_d};

  // ---- (8) F_k = f e; (9) u' = u + du
  wire [3*W-1:0] e9 = sb9_r[0 +: 3*W];
  wire [W-1:0]   u9 = sb9_r[3*W +: W];
  wire [3*W-1:0] fe_d;
  wire [W-1:0]   un_d;
  rheo_scale #(.W(W), .SW(SW), .RND(RND), .OVF(OVF)) u_fe (
    .i_s(f9_r), .i_v(e9), .i_shift(SF), .o_word(fe_d), .o_ovf(fe_ovf));
  rheo_add #(.W(W), .N(1), .SW(SW), .RND(RND), .OVF(OVF)) u_un (
    .i_a(u9), .i_b(du9_r), .o_word(un_d), .o_ovf(un_ovf));
  reg [3*W-1:0] fe10_r;
  reg [W-1:0]   u10_r;
  reg [TW-1:0]  tag10_r;
  reg           v10_r;
  always @(posedge i_clk) {v10_r, tag10_r, u10_r, fe10_r} <= {sb9_r[SBW-1 -: 1 + TW], un_d, fe_d};
  rheo_delay #(.WIDTH(1 + 3*W + W + TW), .DEPTH(OUT_PAD)) u_out_pad (
    .i_clk(i_clk), .i_d({v10_r, fe10_r, u10_r, tag10_r}), .o_q({o_valid, o_fe, o_u, o_tag}));
endmodule
`default_nettype wire
