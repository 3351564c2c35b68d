package io.github.qualmdp.chart;

import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.qtree.QNode;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.qtree.QTree;
import io.github.qualmdp.scenario.Scenario;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Line2D;
import java.awt.geom.Rectangle2D;
import java.awt.geom.RoundRectangle2D;
import java.awt.image.BufferedImage;
import java.util.IdentityHashMap;
import java.util.Locale;
import java.util.Map;

/**
 * The reward tree (paper fig. 5) drawn with Java2D: split nodes show their test
 * ({@code x <= 4.99}, the left branch taken when it holds), leaves their q-state and mean reward,
 * filled with the reward colour. A tidy top-down layout: subtrees are packed side by side as
 * closely as their outlines (contours) allow, level by level; the font shrinks (down to
 * {@value #MIN_FONT} pt) until the tree fits the width, and only then the picture grows wider, up to
 * {@value #MAX_WIDTH} px. A tree wider than that at the smallest font (the hundreds of leaves of a
 * smooth reward) is drawn down to the deepest level that fits, each subtree below it one grey node
 * that says how many leaves it holds and their range of rewards: the figure stays bounded in pixels,
 * memory and time (a tree of 1,300 leaves drawn whole was 39,523 px wide), and {@code qtree.txt}
 * holds every split.
 */
public final class RewardTreeFigure {
    /** Smallest font size tried before the picture is widened. */
    public static final int MIN_FONT = 8;
    private static final int MAX_FONT = 14;
    private static final int MARGIN = 16;
    private static final int TOP = 70;
    /** The widest figure drawn, px: an A3 page at 600 dpi, far beyond any screen. */
    public static final int MAX_WIDTH = 8000;

    private final QTree tree;
    private final double[] rewardRange;
    private final Map<QNode, double[][]> contours = new IdentityHashMap<>();
    private final Map<QNode, Double> offsets = new IdentityHashMap<>();
    private final Map<QNode, Double> xs = new IdentityHashMap<>();
    private FontMetrics fm;
    private double gap;
    /** Split nodes at this level and below are drawn as one collapsed node each. */
    private int cut = Integer.MAX_VALUE;

    private RewardTreeFigure(QTree tree, double[] rewardRange) {
        this.tree = tree;
        this.rewardRange = rewardRange.clone();
    }

    /** The reward tree of model {@code m} (its Q-tree), about {@code width} x {@code height} pixels. */
    public static BufferedImage render(ModelView m, Scenario s, String title, int width, int height) {
        return render(m, AreaGeometry.rewardRange(s), title, width, height);
    }

    /** The reward tree of model {@code m}, its leaves coloured on the reward scale {@code rewardRange} ({@code {lo, hi}}). */
    public static BufferedImage render(ModelView m, double[] rewardRange, String title, int width, int height) {
        return new RewardTreeFigure(m.policy().abstraction().qtree(), rewardRange).draw(title, width, height);
    }

    /** The Q-tree {@code tree} drawn as {@link #render(ModelView, double[], String, int, int)} draws a model's. */
    static BufferedImage render(QTree tree, double[] rewardRange, String title, int width, int height) {
        return new RewardTreeFigure(tree, rewardRange).draw(title, width, height);
    }

    private BufferedImage draw(String title, int width, int height) {
        BufferedImage scratch = new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB);
        Graphics2D sg = scratch.createGraphics();
        sg.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        int depth = tree.depth();
        int font = MAX_FONT;
        double treeWidth = 0;
        for (; font >= MIN_FONT; font--) {
            fm = sg.getFontMetrics(new Font(Font.SANS_SERIF, Font.PLAIN, font));
            double[][] c = layout();
            treeWidth = extent(c);
            double levelH = (height - TOP - MARGIN - nodeHeight(true)) / Math.max(1.0, depth);
            if (treeWidth <= width - 2 * MARGIN && levelH >= nodeHeight(true) + 12) {
                break;
            }
        }
        font = Math.max(font, MIN_FONT);
        while (treeWidth > MAX_WIDTH - 2 * MARGIN && depth > 1) {
            // too wide at the smallest font: collapse the deepest levels until the rest fits
            depth--;
            cut = depth;
            treeWidth = extent(layout());
        }
        sg.dispose();
        int w = (int) Math.max(width, Math.ceil(treeWidth + 2 * MARGIN));
        double levelH = Math.max(nodeHeight(true) + 12, (height - TOP - MARGIN - nodeHeight(true)) / Math.max(1.0, depth));
        int h = (int) Math.max(height, Math.ceil(TOP + MARGIN + nodeHeight(true) + depth * levelH));
        BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setPaint(Color.WHITE);
            g.fillRect(0, 0, w, h);
            g.setPaint(Color.BLACK);
            g.setFont(AreaCharts.TITLE);
            FontMetrics tf = g.getFontMetrics();
            g.drawString(title, (w - tf.stringWidth(title)) / 2f, 26);
            g.setFont(AreaCharts.SUBTITLE);
            g.setPaint(new Color(0x44, 0x44, 0x44));
            String sub = tree.states().size() + " q-states (leaves), depth " + (cut == Integer.MAX_VALUE ? depth
                    : tree.depth() + ", drawn to depth " + cut + " (grey: a subtree's leaves; qtree.txt has them all)")
                    + "; left branch: the test holds, right branch: it does not; leaf fill = mean reward";
            g.drawString(sub, (w - g.getFontMetrics().stringWidth(sub)) / 2f, 46);
            g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, font));
            fm = g.getFontMetrics();
            double[][] c = layout();
            double left = Double.POSITIVE_INFINITY;
            for (double l : c[0]) {
                left = Math.min(left, l);
            }
            double shift = (w - extent(c)) / 2 - left;
            place(tree.root(), shift);
            drawNode(g, tree.root(), 0, levelH, Double.NaN, Double.NaN, null);
        } finally {
            g.dispose();
        }
        return img;
    }

    private static double extent(double[][] c) {
        double l = Double.POSITIVE_INFINITY;
        double r = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < c[0].length; i++) {
            l = Math.min(l, c[0][i]);
            r = Math.max(r, c[1][i]);
        }
        return r - l;
    }

    private double[][] layout() {
        contours.clear();
        offsets.clear();
        gap = fm.charWidth('m') * 1.2;
        return contour(tree.root(), 0);
    }

    /** Whether node {@code n} at {@code level} is drawn as one collapsed node (a split below the cut). */
    private boolean collapsed(QNode n, int level) {
        return level >= cut && n instanceof QNode.Split;
    }

    /** The collapsed subtree's text: its leaves and their range of mean rewards. */
    private static String[] collapsedText(QNode n) {
        double[] r = {Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, 0};
        leaves(n, r);
        return new String[] {String.format(Locale.ROOT, "%d leaves", (long) r[2]), r[0] > r[1] ? "no data"
                : "r " + AreaGeometry.signed(r[0]) + " .. " + AreaGeometry.signed(r[1])};
    }

    private static void leaves(QNode n, double[] r) {
        if (n instanceof QNode.Split s) {
            leaves(s.le(), r);
            leaves(s.gt(), r);
            return;
        }
        double q = ((QNode.Leaf) n).state().reward();
        r[2]++;
        if (!Double.isNaN(q)) {
            r[0] = Math.min(r[0], q);
            r[1] = Math.max(r[1], q);
        }
    }

    /** {left[], right[]} per level below and including the node, relative to its centre. */
    private double[][] contour(QNode n, int level) {
        double w = collapsed(n, level) ? textWidth(collapsedText(n)) : nodeWidth(n);
        double[][] c;
        if (n instanceof QNode.Split s && !collapsed(n, level)) {
            double[][] a = contour(s.le(), level + 1);
            double[][] b = contour(s.gt(), level + 1);
            int common = Math.min(a[0].length, b[0].length);
            double sep = gap;
            for (int i = 0; i < common; i++) {
                sep = Math.max(sep, a[1][i] - b[0][i] + gap);
            }
            double oa = -sep / 2;
            double ob = sep / 2;
            offsets.put(s.le(), oa);
            offsets.put(s.gt(), ob);
            int levels = 1 + Math.max(a[0].length, b[0].length);
            c = new double[2][levels];
            c[0][0] = -w / 2;
            c[1][0] = w / 2;
            for (int i = 1; i < levels; i++) {
                double l = Double.POSITIVE_INFINITY;
                double r = Double.NEGATIVE_INFINITY;
                if (i - 1 < a[0].length) {
                    l = Math.min(l, a[0][i - 1] + oa);
                    r = Math.max(r, a[1][i - 1] + oa);
                }
                if (i - 1 < b[0].length) {
                    l = Math.min(l, b[0][i - 1] + ob);
                    r = Math.max(r, b[1][i - 1] + ob);
                }
                c[0][i] = l;
                c[1][i] = r;
            }
        } else {
            c = new double[][] {{-w / 2}, {w / 2}};
        }
        contours.put(n, c);
        return c;
    }

    private void place(QNode n, double x) {
        xs.put(n, x);
        if (n instanceof QNode.Split s && offsets.containsKey(s.le())) {
            place(s.le(), x + offsets.get(s.le()));
            place(s.gt(), x + offsets.get(s.gt()));
        }
    }

    private String splitText(QNode.Split s) {
        return tree.variables().get(s.var()) + " <= " + String.format(Locale.ROOT, "%.2f", s.threshold());
    }

    private String[] leafText(QState q) {
        return new String[] {q.name(), Double.isNaN(q.reward()) ? "no data" : "r " + AreaGeometry.signed(q.reward())};
    }

    private double nodeWidth(QNode n) {
        double pad = fm.charWidth('n');
        if (n instanceof QNode.Split s) {
            return fm.stringWidth(splitText(s)) + pad * 1.5;
        }
        return textWidth(leafText(((QNode.Leaf) n).state()));
    }

    private double textWidth(String[] t) {
        return Math.max(fm.stringWidth(t[0]), fm.stringWidth(t[1])) + fm.charWidth('n') * 1.5;
    }

    private double nodeHeight(boolean leaf) {
        double line = fm.getAscent() + fm.getDescent();
        return leaf ? 2 * line + 6 : line + 6;
    }

    private void drawNode(Graphics2D g, QNode n, int level, double levelH, double px, double py, String edge) {
        double x = xs.get(n);
        double y = TOP + level * levelH;
        boolean cutHere = collapsed(n, level);
        boolean leaf = n instanceof QNode.Leaf || cutHere;
        double w = cutHere ? textWidth(collapsedText(n)) : nodeWidth(n);
        double h = nodeHeight(leaf);
        if (!Double.isNaN(px)) {
            g.setPaint(new Color(0x70, 0x70, 0x70));
            g.setStroke(new BasicStroke(1.2f));
            g.draw(new Line2D.Double(px, py, x, y));
            Font f = g.getFont();
            g.setFont(f.deriveFont(Math.max(7f, f.getSize2D() - 2)));
            g.setPaint(edge.equals("yes") ? new Color(0x1B, 0x6E, 0x20) : new Color(0xA0, 0x20, 0x20));
            double ex = px + (x - px) * 0.35;
            double ey = py + (y - py) * 0.35;
            FontMetrics m = g.getFontMetrics();
            g.drawString(edge, (float) (ex + (x < px ? -m.stringWidth(edge) - 3 : 3)), (float) ey);
            g.setFont(f);
        }
        RoundRectangle2D r = new RoundRectangle2D.Double(x - w / 2, y, w, h, 8, 8);
        if (cutHere) {
            drawCollapsed(g, r, collapsedText(n), x, y);
        } else if (n instanceof QNode.Split s) {
            g.setPaint(Color.WHITE);
            g.fill(r);
            g.setPaint(new Color(0x55, 0x55, 0x55));
            g.setStroke(new BasicStroke(1f));
            g.draw(r);
            g.setPaint(Color.BLACK);
            String t = splitText(s);
            g.drawString(t, (float) (x - fm.stringWidth(t) / 2.0), (float) (y + 3 + fm.getAscent()));
            drawNode(g, s.le(), level + 1, levelH, x, y + h, "yes");
            drawNode(g, s.gt(), level + 1, levelH, x, y + h, "no");
        } else {
            QState q = ((QNode.Leaf) n).state();
            Color c = AreaCharts.rewardColour(rewardRange, q.reward());
            g.setPaint(c);
            g.fill(r);
            g.setPaint(Color.BLACK);
            g.setStroke(new BasicStroke(1f));
            g.draw(r);
            g.setPaint(Palette.textOn(c));
            String[] t = leafText(q);
            double line = fm.getAscent() + fm.getDescent();
            Font f = g.getFont();
            g.setFont(f.deriveFont(Font.BOLD));
            g.drawString(t[0], (float) (x - g.getFontMetrics().stringWidth(t[0]) / 2.0), (float) (y + 3 + fm.getAscent()));
            g.setFont(f);
            g.drawString(t[1], (float) (x - fm.stringWidth(t[1]) / 2.0), (float) (y + 3 + line + fm.getAscent()));
        }
    }

    private void drawCollapsed(Graphics2D g, RoundRectangle2D r, String[] t, double x, double y) {
        g.setPaint(new Color(0xCF, 0xD8, 0xDC)); // blue-grey: no reward colour is
        g.fill(r);
        g.setPaint(new Color(0x55, 0x55, 0x55));
        g.setStroke(new BasicStroke(1f));
        g.draw(r);
        g.setPaint(Color.BLACK);
        double line = fm.getAscent() + fm.getDescent();
        g.drawString(t[0], (float) (x - fm.stringWidth(t[0]) / 2.0), (float) (y + 3 + fm.getAscent()));
        g.drawString(t[1], (float) (x - fm.stringWidth(t[1]) / 2.0), (float) (y + 3 + line + fm.getAscent()));
    }

}
