`default_nettype none
// Controller (Sec. 3.5): host mode while idle; a run of i_steps steps
// alternates TEM mode (issues edges 0..n_e-1, one per clock, then waits for
// the last edge's accumulator write) and MPM mode (issues masses 0..n_m-1,
// then waits for the last write-back). Counts the clocks of the run.
module rheo_ctrl #(
  parameter integer AWM = 10,
  parameter integer AWE = 12
) (
  input  wire           i_clk,
  input  wire           i_rst,
  // host: start a run
  input  wire           i_run,
  input  wire [31:0]    i_steps,     // >= 1
  input  wire [AWM:0]   i_nm,        // masses, >= 1
  input  wire [AWE:0]   i_ne,        // edges, >= 1
  // the datapath reports the last write of each mode
  input  wire           i_tem_done,
  input  wire           i_mpm_done,
  // modes and issue
  output wire           o_idle,
  output wire           o_tem,
  output wire           o_mpm,
  output wire           o_issue,     // issue o_idx this clock
  output wire           o_last,      // o_idx is the last of its mode
  output wire [AWE-1:0] o_idx,
  output wire [31:0]    o_cycles     // clocks of the last run
);
  localparam [1:0] IDLE = 2'd0, TEM = 2'd1, MPM = 2'd2;
  reg [1:0]   mode_r;
  reg [AWE:0] idx_r;
  reg [31:0]  left_r, cycles_r;

  wire [AWE:0] count = (mode_r == TEM) ? i_ne : {{(AWE-AWM){1'b0}}, i_nm};
  wire issuing = (mode_r != IDLE) && (idx_r < count);

  always @(posedge i_clk) begin
    if (i_rst) begin
      mode_r <= IDLE;
      idx_r <= {(AWE+1){1'b0}};
      left_r <= 32'd0;
      cycles_r <= 32'd0;
    end else begin
      if (mode_r != IDLE) cycles_r <= cycles_r + 32'd1;
      if (issuing) idx_r <= idx_r + 1'b1;
      case (mode_r)
        IDLE: if (i_run) begin
          mode_r <= TEM;
          idx_r <= {(AWE+1){1'b0}};
          left_r <= i_steps;
          cycles_r <= 32'd0;
        end
        TEM: if (i_tem_done) begin
          mode_r <= MPM;
          idx_r <= {(AWE+1){1'b0}};
        end
        MPM: if (i_mpm_done) begin
          idx_r <= {(AWE+1){1'b0}};
          left_r <= left_r - 32'd1;
          mode_r <= (left_r == 32'd1) ? IDLE : TEM;
        end
        default: mode_r <= IDLE;
      endcase
    end
  end
  assign o_idle   = (mode_r == IDLE);
  assign o_tem    = (mode_r == TEM);
  assign o_mpm    = (mode_r == MPM);
  assign o_issue  = issuing;
  assign o_last   = issuing && (idx_r == count - 1'b1);
  assign o_idx    = idx_r[AWE-1:0];
  assign o_cycles = cycles_r;
endmodule
`default_nettype wire
