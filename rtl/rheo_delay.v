`default_nettype none
// DEPTH-clock delay line for side-band data travelling beside a pipelined unit.
module rheo_delay #(
  parameter integer WIDTH = 16,
  parameter integer DEPTH = 1  // >= 0; 0 is a wire
) (
  input  wire             i_clk,
  input  wire [WIDTH-1:0] i_d,
  output wire [WIDTH-1:0] o_q
);
  generate
    if (DEPTH == 0) begin : g_wire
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
