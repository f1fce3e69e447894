`default_nettype none
// One Main module of the circuit (Figs. 4-6): RAMs, TEM, MPM, controller and
// a host port standing in for the PCI core (docs/rtl.md "Host interface").
//
// Host port, used while o_idle: i_host_sel picks a memory, i_host_addr a word.
// Writes take effect at the clock edge; o_host_rdata shows the word addressed
// in the previous clock.
//   sel 0 x, 1 v, 2 fext, 3 f_R, 4 f_S (3 words {z,y,x}, W bits each),
//   sel 5 fixed flag (bit 0), 6 edge {b, a} (AWM bits each), 7 u (W bits),
//   sel 8 registers: 0 n_m, 1 n_e, 2 A, 3 B, 4 -c2, 5 h (TEM), 6 1/m, 7 h
//         (constants: {w[SW-1:0], word[CW-1:0]}, w at bit 16), 8 symplectic;
//         read: 0 D_TE, 1 D_MM, 2 the build {AWE, AWM, OVF, RND, LF, LW, F, W}
//         (8 bits each, W in bits 7:0).
// i_run (one clock, while idle) runs i_steps steps; o_cycles counts them.
//
// Clocks per step: exactly n_e + D_TE (TEM mode) + n_m + D_MM (MPM mode), the
// planner's eq. (14)-(16) for one module. The defaults are the paper's d_te =
// 90 (CORDIC square root 33, divider 32) and d_mm = 8; D_TE must be at least
// SQRT_LAT + RECIP_LAT + 12 and D_MM at least 7 (registers pad the rest).
module rheo_top #(
  parameter integer W   = 16,  // word (Q7.8: 16 bits, 8 fraction bits)
  parameter integer F   = 8,
  parameter integer LW  = 32,  // squared length register
  parameter integer LF  = 16,
  parameter integer CW  = 16,  // constant words
  parameter integer SW  = 5,
  parameter integer RND = 1,   // 0 truncate, 1 half-up, 2 half-even
  parameter integer OVF = 0,   // 0 wrap, 1 saturate
  parameter integer AWM = 10,  // mass address bits
  parameter integer AWE = 12,  // edge address bits
  parameter integer SQRT_LAT  = 33,  // clocks given to the square root (paper: 33)
  parameter integer RECIP_LAT = 32,  // clocks given to the divider (paper: 32)
  parameter integer D_TE = 90,       // TEM mode clocks beyond n_e (paper: 90)
  parameter integer D_MM = 8         // MPM mode clocks beyond n_m (paper: 8)
) (
  input  wire           i_clk,
  input  wire           i_rst,
  // host port
  input  wire           i_host_we,
  input  wire [3:0]     i_host_sel,
  input  wire [AWE-1:0] i_host_addr,
  input  wire [63:0]    i_host_wdata,
  output wire [63:0]    o_host_rdata,
  // run control
  input  wire           i_run,
  input  wire [31:0]    i_steps,
  output wire           o_idle,
  output wire [31:0]    o_cycles
);
  localparam integer VW = 3 * W;
  localparam integer TAGW = 1 + AWE + 2 * AWM;  // last, k, a, b
  // TEM mode: 2 clocks of RAM reads, the TEM (SQRT_LAT + RECIP_LAT + 9), one
  // accumulator write; MPM mode: 1 clock of RAM read, the MPM (6).
  localparam integer TEM_PAD = D_TE - (SQRT_LAT + RECIP_LAT + 12);
  localparam integer MPM_PAD = D_MM - 7;

  // ---- registers written by the host
  reg [AWM:0]   nm_r;
  reg [AWE:0]   ne_r;
  reg [CW-1:0]  ca_r, cb_r, cc2_r, cht_r, cminv_r, ch_r;
  reg [SW-1:0]  wa_r, wb_r, wc2_r, wht_r, wminv_r, wh_r;
  reg           sym_r;
  wire          host = o_idle;
  wire [AWM-1:0] haddr = i_host_addr[AWM-1:0];
  wire hw_sel [0:8];
  genvar g;
  generate
    for (g = 0; g < 9; g = g + 1) begin : g_hsel
      assign hw_sel[g] = host && i_host_we && (i_host_sel == g);
    end
  endgenerate
  always @(posedge i_clk) begin
    if (hw_sel[8]) begin
      case (i_host_addr[3:0])
        4'd0: nm_r <= i_host_wdata[AWM:0];
        4'd1: ne_r <= i_host_wdata[AWE:0];
        4'd2: {wa_r, ca_r} <= {i_host_wdata[16 +: SW], i_host_wdata[CW-1:0]};
        4'd3: {wb_r, cb_r} <= {i_host_wdata[16 +: SW], i_host_wdata[CW-1:0]};
        4'd4: {wc2_r, cc2_r} <= {i_host_wdata[16 +: SW], i_host_wdata[CW-1:0]};
        4'd5: {wht_r, cht_r} <= {i_host_wdata[16 +: SW], i_host_wdata[CW-1:0]};
        4'd6: {wminv_r, cminv_r} <= {i_host_wdata[16 +: SW], i_host_wdata[CW-1:0]};
        4'd7: {wh_r, ch_r} <= {i_host_wdata[16 +: SW], i_host_wdata[CW-1:0]};
        4'd8: sym_r <= i_host_wdata[0];
        default: ;
      endcase
    end
  end

  // ---- controller
  wire tem_mode, mpm_mode, issue, last;
  wire [AWE-1:0] idx;
  wire tem_done, mpm_done;
  rheo_ctrl #(.AWM(AWM), .AWE(AWE)) u_ctrl (
    .i_clk(i_clk), .i_rst(i_rst), .i_run(i_run), .i_steps(i_steps), .i_nm(nm_r), .i_ne(ne_r),
    .i_tem_done(tem_done), .i_mpm_done(mpm_done), .o_idle(o_idle), .o_tem(tem_mode), .o_mpm(mpm_mode),
    .o_issue(issue), .o_last(last), .o_idx(idx), .o_cycles(o_cycles));

  // ---- TEM issue: t edge and u read, t+1 x and v read, t+2 into the pipeline
  wire [2*AWM-1:0] edge_a_rd;
  wire [W-1:0]     u_b_rd;
  reg              t1_valid_r, t1_last_r, t2_valid_r, t2_last_r;
  reg [AWE-1:0]    t1_k_r, t2_k_r;
  reg [AWM-1:0]    t2_a_r, t2_b_r;
  reg [W-1:0]      t2_u_r;
  wire [AWM-1:0]   t1_a = edge_a_rd[AWM-1:0];
  wire [AWM-1:0]   t1_b = edge_a_rd[2*AWM-1:AWM];
  always @(posedge i_clk) begin
    t1_valid_r <= issue && tem_mode;
    t1_last_r  <= last;
    t1_k_r     <= idx;
    t2_valid_r <= t1_valid_r;
    t2_last_r  <= t1_last_r;
    t2_k_r     <= t1_k_r;
    t2_a_r     <= t1_a;
    t2_b_r     <= t1_b;
    t2_u_r     <= u_b_rd;
  end

  // ---- MPM issue: t read, t+1 into the pipeline
  reg           m1_valid_r, m1_last_r;
  reg [AWM-1:0] m1_i_r;
  always @(posedge i_clk) begin
    m1_valid_r <= issue && mpm_mode;
    m1_last_r  <= last;
    m1_i_r     <= idx[AWM-1:0];
  end

  // ---- memories
  wire [VW-1:0] x_a_rd, x_b_rd, v_a_rd, v_b_rd, fext_b_rd, fr_b_rd, fs_b_rd;
  wire [VW-1:0] unused_a_fext, unused_a_fr, unused_a_fs;
  wire [0:0]    fix_b_rd, unused_a_fix;
  wire [2*AWM-1:0] edge_b_rd;
  wire [W-1:0]  unused_a_u;
  wire          mpm_out_valid;
  wire [AWM:0]  mpm_out_tag;
  wire [VW-1:0] mpm_out_x, mpm_out_v;
  wire [AWM-1:0] mpm_wr = mpm_out_tag[AWM-1:0];
  wire [AWM-1:0] mass_b = host ? haddr : tem_mode ? t1_b : idx[AWM-1:0];

  rheo_ram #(.DW(VW), .AW(AWM)) u_x (.i_clk(i_clk),
    .i_a_addr(host ? haddr : tem_mode ? t1_a : mpm_wr), .i_a_we(hw_sel[0] || mpm_out_valid),
    .i_a_wdata(host ? i_host_wdata[VW-1:0] : mpm_out_x), .o_a_rdata(x_a_rd),
    .i_b_addr(mass_b), .o_b_rdata(x_b_rd));
  rheo_ram #(.DW(VW), .AW(AWM)) u_v (.i_clk(i_clk),
    .i_a_addr(host ? haddr : tem_mode ? t1_a : mpm_wr), .i_a_we(hw_sel[1] || mpm_out_valid),
    .i_a_wdata(host ? i_host_wdata[VW-1:0] : mpm_out_v), .o_a_rdata(v_a_rd),
    .i_b_addr(mass_b), .o_b_rdata(v_b_rd));
  rheo_ram #(.DW(VW), .AW(AWM)) u_fext (.i_clk(i_clk),
    .i_a_addr(haddr), .i_a_we(hw_sel[2]), .i_a_wdata(i_host_wdata[VW-1:0]), .o_a_rdata(unused_a_fext),
    .i_b_addr(host ? haddr : idx[AWM-1:0]), .o_b_rdata(fext_b_rd));
  rheo_ram #(.DW(1), .AW(AWM)) u_fix (.i_clk(i_clk),
    .i_a_addr(haddr), .i_a_we(hw_sel[5]), .i_a_wdata(i_host_wdata[0]), .o_a_rdata(unused_a_fix),
    .i_b_addr(host ? haddr : idx[AWM-1:0]), .o_b_rdata(fix_b_rd));
  rheo_ram #(.DW(2*AWM), .AW(AWE)) u_edge (.i_clk(i_clk),
    .i_a_addr(host ? i_host_addr : idx), .i_a_we(hw_sel[6]), .i_a_wdata(i_host_wdata[2*AWM-1:0]),
    .o_a_rdata(edge_a_rd), .i_b_addr(i_host_addr), .o_b_rdata(edge_b_rd));

  // ---- TEM pipeline
  wire           tem_valid;
  wire [VW-1:0]  tem_fe;
  wire [W-1:0]   tem_u;
  wire [TAGW-1:0] tem_tag;
  rheo_tem #(.W(W), .F(F), .LW(LW), .LF(LF), .CW(CW), .SW(SW), .RND(RND), .OVF(OVF), .TW(TAGW),
             .SQRT_LAT(SQRT_LAT), .RECIP_LAT(RECIP_LAT), .OUT_PAD(TEM_PAD)) u_tem (
    .i_clk(i_clk), .i_valid(t2_valid_r), .i_xa(x_a_rd), .i_xb(x_b_rd), .i_va(v_a_rd), .i_vb(v_b_rd),
    .i_u(t2_u_r), .i_tag({t2_last_r, t2_k_r, t2_b_r, t2_a_r}),
    .i_ca(ca_r), .i_cb(cb_r), .i_cc2(cc2_r), .i_cht(cht_r), .i_wa(wa_r), .i_wb(wb_r), .i_wc2(wc2_r), .i_wht(wht_r),
    .o_valid(tem_valid), .o_fe(tem_fe), .o_u(tem_u), .o_tag(tem_tag));
  wire [AWM-1:0] tem_a = tem_tag[AWM-1:0];
  wire [AWM-1:0] tem_b = tem_tag[2*AWM-1:AWM];
  wire [AWE-1:0] tem_k = tem_tag[2*AWM +: AWE];

  rheo_ram #(.DW(W), .AW(AWE)) u_u (.i_clk(i_clk),
    .i_a_addr(host ? i_host_addr : tem_k), .i_a_we(hw_sel[7] || tem_valid),
    .i_a_wdata(host ? i_host_wdata[W-1:0] : tem_u), .o_a_rdata(unused_a_u),
    .i_b_addr(host ? i_host_addr : idx), .o_b_rdata(u_b_rd));

  // ---- force accumulators (Sec. 3.5): f_R[a] -= F_k, f_S[b] += F_k; read one
  // clock after the pipeline output, written the next, with forwarding of the
  // previous write to the same vertex.
  reg            p1_valid_r, p1_last_r;
  reg [AWM-1:0]  p1_a_r, p1_b_r;
  reg [VW-1:0]   p1_fe_r;
  reg            lw_valid_r;
  reg [AWM-1:0]  lw_a_r, lw_b_r;
  reg [VW-1:0]   lw_r_r, lw_s_r;
  wire [VW-1:0]  old_r = (lw_valid_r && lw_a_r == p1_a_r) ? lw_r_r : fr_b_rd;
  wire [VW-1:0]  old_s = (lw_valid_r && lw_b_r == p1_b_r) ? lw_s_r : fs_b_rd;
  wire [VW-1:0]  new_r, new_s;
  generate
    for (g = 0; g < 3; g = g + 1) begin : g_acc
      wire ovf_r, ovf_s;
      rheo_quantize #(.IW(W+1), .OW(W), .SW(SW), .RND(RND), .OVF(OVF)) u_qr (
        .i_value({old_r[W*g+W-1], old_r[W*g +: W]} - {p1_fe_r[W*g+W-1], p1_fe_r[W*g +: W]}),
        .i_shift({SW{1'b0}}), .o_word(new_r[W*g +: W]), .o_ovf(ovf_r));
      rheo_quantize #(.IW(W+1), .OW(W), .SW(SW), .RND(RND), .OVF(OVF)) u_qs (
        .i_value({old_s[W*g+W-1], old_s[W*g +: W]} + {p1_fe_r[W*g+W-1], p1_fe_r[W*g +: W]}),
        .i_shift({SW{1'b0}}), .o_word(new_s[W*g +: W]), .o_ovf(ovf_s));
    end
  endgenerate
  always @(posedge i_clk) begin
    p1_valid_r <= tem_valid;
    p1_last_r  <= tem_valid && tem_tag[TAGW-1];
    p1_a_r     <= tem_a;
    p1_b_r     <= tem_b;
    p1_fe_r    <= tem_fe;
    lw_valid_r <= p1_valid_r;
    lw_a_r     <= p1_a_r;
    lw_b_r     <= p1_b_r;
    lw_r_r     <= new_r;
    lw_s_r     <= new_s;
  end
  assign tem_done = p1_valid_r && p1_last_r;

  wire mpm_clear = issue && mpm_mode;
  rheo_ram #(.DW(VW), .AW(AWM)) u_fr (.i_clk(i_clk),
    .i_a_addr(host ? haddr : mpm_mode ? idx[AWM-1:0] : p1_a_r),
    .i_a_we(hw_sel[3] || p1_valid_r || mpm_clear),
    .i_a_wdata(host ? i_host_wdata[VW-1:0] : mpm_mode ? {VW{1'b0}} : new_r), .o_a_rdata(unused_a_fr),
    .i_b_addr(host ? haddr : mpm_mode ? idx[AWM-1:0] : tem_a), .o_b_rdata(fr_b_rd));
  rheo_ram #(.DW(VW), .AW(AWM)) u_fs (.i_clk(i_clk),
    .i_a_addr(host ? haddr : mpm_mode ? idx[AWM-1:0] : p1_b_r),
    .i_a_we(hw_sel[4] || p1_valid_r || mpm_clear),
    .i_a_wdata(host ? i_host_wdata[VW-1:0] : mpm_mode ? {VW{1'b0}} : new_s), .o_a_rdata(unused_a_fs),
    .i_b_addr(host ? haddr : mpm_mode ? idx[AWM-1:0] : tem_b), .o_b_rdata(fs_b_rd));

  // ---- MPM pipeline
  rheo_mpm #(.W(W), .CW(CW), .SW(SW), .RND(RND), .OVF(OVF), .TW(AWM+1), .OUT_PAD(MPM_PAD)) u_mpm (
    .i_clk(i_clk), .i_valid(m1_valid_r), .i_tag({m1_last_r, m1_i_r}), .i_fixed(fix_b_rd[0]),
    .i_x(x_b_rd), .i_v(v_b_rd), .i_fext(fext_b_rd), .i_fr(fr_b_rd), .i_fs(fs_b_rd),
    .i_cminv(cminv_r), .i_ch(ch_r), .i_wminv(wminv_r), .i_wh(wh_r), .i_symplectic(sym_r),
    .o_valid(mpm_out_valid), .o_tag(mpm_out_tag), .o_x(mpm_out_x), .o_v(mpm_out_v));
  assign mpm_done = mpm_out_valid && mpm_out_tag[AWM];

  // ---- host read-back
  reg [3:0] rsel_r, raddr_r;
  always @(posedge i_clk) begin
    rsel_r  <= i_host_sel;
    raddr_r <= i_host_addr[3:0];
  end
  localparam [63:0] BUILD = {AWE[7:0], AWM[7:0], OVF[7:0], RND[7:0], LF[7:0], LW[7:0], F[7:0], W[7:0]};
  localparam [31:0] DTE32 = D_TE;
  localparam [31:0] DMM32 = D_MM;
  reg [63:0] rdata;
  always @(*) begin
    rdata = 64'd0;
    case (rsel_r)
      4'd0: rdata[VW-1:0] = x_b_rd;
      4'd1: rdata[VW-1:0] = v_b_rd;
      4'd2: rdata[VW-1:0] = fext_b_rd;
      4'd3: rdata[VW-1:0] = fr_b_rd;
      4'd4: rdata[VW-1:0] = fs_b_rd;
      4'd5: rdata[0] = fix_b_rd[0];
      4'd6: rdata[2*AWM-1:0] = edge_b_rd;
      4'd7: rdata[W-1:0] = u_b_rd;
      4'd8: case (raddr_r)
        4'd0: rdata[31:0] = DTE32;
        4'd1: rdata[31:0] = DMM32;
        4'd2: rdata = BUILD;
        default: ;
      endcase
      default: ;
    endcase
  end
  assign o_host_rdata = rdata;
endmodule
`default_nettype wire
