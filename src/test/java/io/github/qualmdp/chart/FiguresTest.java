package io.github.qualmdp.chart;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.qualmdp.cli.Main;
import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.learn.ModelView;
import io.github.qualmdp.qtree.QState;
import io.github.qualmdp.scenario.Region;
import io.github.qualmdp.scenario.Rect;
import io.github.qualmdp.sim.World;

import java.awt.Color;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.List;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The figures of a real (small) run, looked at pixel by pixel as a person would. */
class FiguresTest {
    @TempDir
    static Path tmp;
    static Path dir;
    static RunData run;

    @BeforeAll
    static void runPipeline() {
        dir = tmp.resolve("run");
        int code = Main.run("run", "goals-and-pits", "--out", dir.toString(), "--eval-episodes", "200", "--repeat", "1",
                "--oracle-cell", "0.1", "--oracle-samples", "16");
        assertEquals(0, code);
        run = RunData.load(dir);
    }

    static Region region(String name) {
        return run.scenario().regions().stream().filter(r -> name.equals(r.name())).findFirst().orElseThrow();
    }

    /** A point inside a rectangular region, off its centre (where its label is written). */
    static double[] inside(Region r) {
        Rect b = (Rect) r.shape();
        return new double[] {(b.xMin() + b.xMax()) / 2, b.yMin() + 0.8 * (b.yMax() - b.yMin())};
    }

    static boolean bluish(Color c) {
        return c.getBlue() > c.getRed() + 20 && c.getBlue() > c.getGreen() + 10;
    }

    static boolean yellowish(Color c) {
        return c.getRed() > c.getBlue() + 40 && c.getGreen() > c.getBlue() + 20;
    }

    static double luminance(Color c) {
        return Palette.luminance(c);
    }

    @Test
    void runWritesEveryFigureAsAnImageOfAboutEightHundredPixels() throws IOException {
        for (String f : List.of("area.png", "reward-tree.png", "partition.png", "policy.png", "policy-grid.png",
                "policy-oracle.png", "values.png", "values-grid.png", "values-oracle.png", "loss.png", "loss-grid.png")) {
            Path p = dir.resolve(f);
            assertTrue(Files.isRegularFile(p), f);
            BufferedImage img = ImageIO.read(p.toFile());
            assertTrue(img.getHeight() >= 700 && img.getHeight() <= 1200, f + " height " + img.getHeight());
            assertTrue(img.getWidth() >= 600 && img.getWidth() <= 1600, f + " width " + img.getWidth());
        }
        List<Path> again = Figures.writeRunFigures(dir);
        assertTrue(again.size() >= 9);
        assertFalse(Files.list(dir).anyMatch(p -> p.getFileName().toString().endsWith(".tmp")));
    }

    @Test
    void theRunsParallelFiguresFromMemoryAreTheFiguresOfTheFolderDrawnOneByOne() throws IOException {
        // run drew its figures from the models in memory, several at a time; draw them again from the
        // files it wrote, one after the other, and compare the bytes that the product's encoder gives
        List<Figure> figures = Figures.runFigures(RunData.load(dir));
        assertTrue(figures.size() >= 10);
        assertEquals(figures.stream().map(Figure::file).toList(), Figures.runFigureFiles(run),
                "the files named without drawing are the figures drawn, in their order");
        for (Figure f : figures) {
            java.io.ByteArrayOutputStream png = new java.io.ByteArrayOutputStream();
            PngWriter.write(f.render(Figures.SIZE).image(), png);
            byte[] written = Files.readAllBytes(dir.resolve(f.file()));
            assertTrue(java.util.Arrays.equals(png.toByteArray(), written), f.file() + " differs");
        }
    }

    /** The colour of median luminance among points of column {@code x} (q-state outlines cross some of them). */
    static Color medianAlong(Rendered r, double x) {
        List<Color> cs = new java.util.ArrayList<>();
        for (double y = 1.3; y < 9; y += 1.1) {
            cs.add(r.colourAt(x, y));
        }
        cs.sort(Comparator.comparingDouble(FiguresTest::luminance));
        return cs.get(cs.size() / 2);
    }

    @Test
    void lossIsWhiteWhereThePolicyLosesNothingAndDarkerRedWhereItLosesMore() {
        // four columns of cells along x: a loss of 8 (the top of the scale), 2, 0 and 20 (above it)
        double[][] loss = new double[4][3];
        double[] col = {8, 2, 0, 20};
        for (int i = 0; i < 4; i++) {
            java.util.Arrays.fill(loss[i], col[i]);
        }
        io.github.qualmdp.scenario.Area a = run.scenario().area();
        io.github.qualmdp.eval.LossMap m = new io.github.qualmdp.eval.LossMap(a, loss, 1);
        Rendered r = Rendered.of(AreaCharts.loss(run, run.grid(), m, 8, "loss"), 800, 800,
                AreaGeometry.aspect(run.scenario()));
        Color top = medianAlong(r, a.xMin() + 0.125 * a.width());
        Color some = medianAlong(r, a.xMin() + 0.375 * a.width());
        Color none = medianAlong(r, a.xMin() + 0.625 * a.width());
        Color above = medianAlong(r, a.xMin() + 0.875 * a.width());
        assertTrue(top.getRed() > top.getGreen() + 80 && top.getRed() > top.getBlue() + 60, "loss 8 is dark red: " + top);
        assertTrue(some.getRed() > some.getGreen() + 20 && luminance(some) > luminance(top) + 30,
                "loss 2 is a lighter red: " + some + " vs " + top);
        assertTrue(none.getRed() > 235 && none.getGreen() > 235 && none.getBlue() > 235, "no loss is white: " + none);
        assertEquals(top, above, "a loss above the scale saturates");
        assertTrue(r.chart().getSubtitles().stream().anyMatch(t -> t instanceof org.jfree.chart.title.TextTitle tt
                && tt.getText().contains("cells above 8.0 saturate")), "the subtitle says that cells saturate");
    }

    @Test
    void areaShowsGoalsInBlueDarkerForHigherRewardAndZonesInYellowDarkerForMoreNegative() {
        Rendered r = Rendered.of(AreaCharts.area(run), 800, 800, AreaGeometry.aspect(run.scenario()));
        Color high = r.colourAt(inside(region("goal-high"))[0], inside(region("goal-high"))[1]);
        Color low = r.colourAt(inside(region("goal-low"))[0], inside(region("goal-low"))[1]);
        Color deep = r.colourAt(inside(region("pit-deep"))[0], inside(region("pit-deep"))[1]);
        Color shallow = r.colourAt(inside(region("pit-shallow"))[0], inside(region("pit-shallow"))[1]);
        Color free = r.colourAt(5.0, 1.0);
        assertTrue(bluish(high), "goal-high " + high);
        assertTrue(bluish(low), "goal-low " + low);
        assertTrue(luminance(high) < luminance(low), "higher reward is darker: " + high + " vs " + low);
        assertTrue(yellowish(deep), "pit-deep " + deep);
        assertTrue(yellowish(shallow), "pit-shallow " + shallow);
        assertTrue(luminance(deep) < luminance(shallow), "more negative is darker: " + deep + " vs " + shallow);
        assertTrue(Math.abs(free.getRed() - free.getBlue()) < 10 && Math.abs(free.getGreen() - free.getBlue()) < 10,
                "zero reward is neutral: " + free);
        // the data area is square (10 m x 10 m): metres per pixel equal on both axes
        assertEquals(r.dataArea().getWidth(), r.dataArea().getHeight(), 3);
        Point2D start = r.toPixel(run.scenario().start().x(), run.scenario().start().y());
        Color st = new Color(r.image().getRGB((int) start.getX(), (int) start.getY()));
        assertTrue(st.getRed() > 150 && st.getGreen() < 80, "the start is marked in red: " + st);
    }

    @Test
    void partitionFillsEachQStateByItsReward() {
        ModelView m = run.qualitative();
        Rendered r = Rendered.of(AreaCharts.partition(run, m, "p"), 800, 800, 1);
        QState best = m.qstates().stream().max(Comparator.comparingDouble(QState::reward)).orElseThrow();
        QState worst = m.qstates().stream().min(Comparator.comparingDouble(QState::reward)).orElseThrow();
        assertTrue(best.reward() > 0 && worst.reward() < 0);
        double[] b = AreaGeometry.xy(m, best, run.scenario().area());
        double[] w = AreaGeometry.xy(m, worst, run.scenario().area());
        assertTrue(bluish(r.colourAt((b[0] + b[1]) / 2, b[2] + 0.15 * (b[3] - b[2]))));
        assertTrue(yellowish(r.colourAt((w[0] + w[1]) / 2, w[2] + 0.15 * (w[3] - w[2]))));
        // every box is outlined: the pixel on a shared edge between two boxes is dark
        double[] e = AreaGeometry.xy(m, m.qstates().get(0), run.scenario().area());
        double edgeX = e[1];
        Point2D px = r.toPixel(edgeX, (e[2] + e[3]) / 2);
        double min = 255;
        for (int dx = -2; dx <= 2; dx++) {
            min = Math.min(min, luminance(new Color(r.image().getRGB((int) Math.round(px.getX()) + dx, (int) px.getY()))));
        }
        double fill = luminance(r.colourAt((e[0] + e[1]) / 2, e[2] + 0.1 * (e[3] - e[2])));
        assertTrue(min < fill - 40, "q0's right edge is outlined: " + min + " vs fill " + fill);
    }

    /** The widest run of dark pixels across the arrow axis at {@code t} pixels from the centre. */
    static int width(BufferedImage img, Point2D c, double ux, double uy, double t) {
        int best = 0;
        int runLen = 0;
        for (int s = -14; s <= 14; s++) {
            int x = (int) Math.round(c.getX() + ux * t - uy * s);
            int y = (int) Math.round(c.getY() + uy * t + ux * s);
            boolean dark = luminance(new Color(img.getRGB(x, y))) < 60;
            runLen = dark ? runLen + 1 : 0;
            best = Math.max(best, runLen);
        }
        return best;
    }

    void assertArrowsPointTheWayThePolicySays(ModelView m, int maxChecked) {
        Rendered r = Rendered.of(AreaCharts.policy(run, m, "p"), 800, 800, 1);
        double ppm = r.dataArea().getWidth() / run.scenario().area().width();
        int checked = 0;
        for (AreaGeometry.PolicyArrow a : AreaGeometry.arrows(run, m)) {
            double fromStart = Math.hypot(a.x() - run.scenario().start().x(), a.y() - run.scenario().start().y());
            if (!a.main() || a.length() * ppm < 20 || checked >= maxChecked || fromStart < 0.6) {
                continue;
            }
            assertEquals(m.policy().act(run.observe(a.x(), a.y())), a.action(), "arrow of q" + a.qstate());
            Point2D c = r.toPixel(a.x(), a.y());
            double[] u = World.unit(a.action());
            double ux = u[0];
            double uy = -u[1]; // image y grows downwards
            double half = a.length() * ppm / 2;
            int ahead = 0;
            int behind = 0;
            for (double t = 0.3 * half; t <= 0.85 * half; t += 1) {
                ahead = Math.max(ahead, width(r.image(), c, ux, uy, t));
                behind = Math.max(behind, width(r.image(), c, ux, uy, -t));
            }
            assertTrue(behind >= 1, "a shaft behind the centre of q" + a.qstate());
            assertTrue(ahead > behind + 2, "the head is ahead, towards " + World.ACTIONS.get(a.action())
                    + " (q" + a.qstate() + "): widths " + ahead + " ahead, " + behind + " behind");
            checked++;
        }
        assertTrue(checked >= 3, "checked " + checked + " arrows");
    }

    @Test
    void qualitativeArrowsPointTheWayThePolicySays() {
        assertArrowsPointTheWayThePolicySays(run.qualitative(), 50);
    }

    @Test
    void gridArrowsPointTheWayThePolicySays() {
        assertArrowsPointTheWayThePolicySays(run.grid(), 40);
    }

    @Test
    void oracleArrowsPointTheWayTheOracleActs() {
        Rendered r = Rendered.of(AreaCharts.oraclePolicy(run, 1.0), 800, 800, 1);
        double ppm = r.dataArea().getWidth() / run.scenario().area().width();
        int checked = 0;
        for (double x = 0.5; x < 10; x += 1.0) {
            for (double y = 0.5; y < 10; y += 1.0) {
                int a = run.oracle().act(run.observe(x, y));
                double[] u = World.unit(a);
                Point2D c = r.toPixel(x, y);
                double half = 0.35 * ppm;
                int ahead = 0;
                int behind = 0;
                for (double t = 0.3 * half; t <= 0.85 * half; t += 1) {
                    ahead = Math.max(ahead, width(r.image(), c, u[0], -u[1], t));
                    behind = Math.max(behind, width(r.image(), c, u[0], -u[1], -t));
                }
                assertTrue(ahead > behind + 2, "oracle arrow at " + x + "," + y);
                checked++;
            }
        }
        assertEquals(100, checked);
    }

    @Test
    void heatMapsAreBrighterAtTheBestGoalThanAtTheWorstZone() {
        double[] range = AreaGeometry.valueRange(run);
        double[] goal = inside(region("goal-high"));
        double[] pit = inside(region("pit-deep"));
        for (Rendered r : List.of(
                Rendered.of(AreaCharts.values(run, run.qualitative(), range[0], range[1], "v"), 800, 800, 1),
                Rendered.of(AreaCharts.values(run, run.grid(), range[0], range[1], "v"), 800, 800, 1),
                Rendered.of(AreaCharts.oracleValues(run, range[0], range[1]), 800, 800, 1))) {
            double g = luminance(r.colourAt(goal[0], goal[1] - 0.5));
            double p = luminance(r.colourAt(pit[0], pit[1] - 0.5));
            assertTrue(g > p + 40, r.chart().getTitle().getText() + ": goal " + g + ", pit " + p);
        }
    }

    @Test
    void rewardTreeShowsEveryLeafFilledByItsReward() {
        ModelView m = run.qualitative();
        BufferedImage img = RewardTreeFigure.render(m, run.scenario(), "t", 800, 800);
        assertTrue(img.getWidth() <= 1600 && img.getHeight() <= 1200);
        QState best = m.qstates().stream().max(Comparator.comparingDouble(QState::reward)).orElseThrow();
        int goal = AreaCharts.rewardColour(run.scenario(), best.reward()).getRGB();
        long n = 0;
        for (int x = 0; x < img.getWidth(); x++) {
            for (int y = 0; y < img.getHeight(); y++) {
                n += img.getRGB(x, y) == goal ? 1 : 0;
            }
        }
        assertTrue(n > 150, "the best leaf's box is filled with its colour: " + n + " pixels");
    }

    @Test
    void aFolderWithoutARunOrWithACorruptModelIsReportedByName() throws IOException {
        Path empty = Files.createDirectories(tmp.resolve("empty"));
        InvalidInputException e = assertThrows(InvalidInputException.class, () -> Figures.writeRunFigures(empty));
        assertTrue(e.getMessage().contains("holds no run"), e.getMessage());
        Path bad = Files.createDirectories(tmp.resolve("bad"));
        Files.copy(dir.resolve("scenario.json"), bad.resolve("scenario.json"));
        Files.writeString(bad.resolve("model.json"), "{\"format\": \"qualmdp-model/1\", \"schema\": ");
        e = assertThrows(InvalidInputException.class, () -> RunData.load(bad));
        assertTrue(e.getMessage().contains("model.json"), e.getMessage());
    }

    @Test
    void comparisonChartsFromATable() throws IOException {
        Path d = Files.createDirectories(tmp.resolve("cmp"));
        Path csv = d.resolve("table.csv");
        Files.writeString(csv, "scenario,model,qStates,states,nonZeros,learnSeconds,solveSeconds,gridOverModelSolve,"
                + "scoreMean,scoreSe,oracleJ,randomJ,seeds\n"
                + "a,qualitative,5,45,1000,0.4,0.0007,200,0.55,0.01,33,2,3\n"
                + "a,grid,400,3600,170000,0.3,0.14,1,0.95,0.01,33,2,3\n");
        List<Path> files = Figures.writeComparisonFigures(csv, d);
        assertEquals(3, files.size());
        for (Path p : files) {
            assertTrue(ImageIO.read(p.toFile()).getWidth() >= 600, p.toString());
        }
        ComparisonCharts.Table t = ComparisonCharts.read(csv);
        assertEquals(2, t.rows().size());
        assertEquals(3600, t.rows().get(1).states());
        Files.writeString(csv, "scenario,model,states,solveSeconds,scoreMean,scoreSe\na,q,x,1,1,1\n");
        InvalidInputException e = assertThrows(InvalidInputException.class, () -> ComparisonCharts.read(csv));
        assertTrue(e.getMessage().contains("2"), e.getMessage());
    }
}
