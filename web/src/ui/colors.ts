export const CABLE_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#17becf", "#bcbd22", "#393b79", "#637939"];
export const AXIS_COLORS = ["#d62728", "#2ca02c", "#1f77b4"];
