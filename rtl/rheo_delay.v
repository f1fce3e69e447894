`default_nettype none
// DEPTH-clock delay line for side-band data travelling beside a pipelined unit
// and for latency padding. No reset and no enable, so synthesis may map it to
// shift-register LUTs (SRL16 on Virtex-II). A negative DEPTH (a latency
// parameter below a unit's own latency) is an elaboration error.
module rheo_delay #(
  parameter integer WIDTH = 16,
  parameter integer DEPTH = 1  // >= 0; 0 is a wire
) (
  input  wire             i_clk,
  input  wire [WIDTH-1:0] i_d,
  output wire [WIDTH-1:0] o_q
);
  generate
    if (DEPTH < 0) begin : g_bad
      rheo_error_latency_parameter_below_the_units_own_latency u_error ();
    end else if (DEPTH == 0) begin : g_wire
      assign o_q = i_d;
    end else begin : g_regs
      reg [WIDTH-1:0] pipe_r [0:DEPTH-1];
      integer j;
      always @(posedge i_clk) begin
        pipe_r[0] <= i_d;
        for (j = 1; j < DEPTH; j = j + 1) pipe_r[j] <= pipe_r[j-1];
      end
      assign o_q = pipe_r[DEPTH-1];
    end
  endgenerate
endmodule
`default_nettype wire
