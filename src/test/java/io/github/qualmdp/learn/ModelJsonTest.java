package io.github.qualmdp.learn;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.qualmdp.bn.Cpt;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

/** The CPT rows written as text are what Jackson's pretty printer writes for the same numbers as nodes. */
class ModelJsonTest {
    @Test
    void cptRowsTextIsJacksonsOutputForTheSameNumbers() throws Exception {
        ObjectMapper mapper = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
        SplittableRandom rnd = new SplittableRandom(3);
        double[] special = {0.0, -0.0, 1.0, 0.1, 1e-300, Double.MIN_VALUE, 0.30000000000000004, 2.0 / 3};
        for (int trial = 0; trial < 30; trial++) {
            int card = 1 + rnd.nextInt(5);
            int parentCard = 1 + rnd.nextInt(4);
            double[] t = new double[parentCard * card];
            for (int r = 0; r < parentCard; r++) {
                double sum = 0;
                for (int k = 0; k < card; k++) {
                    t[r * card + k] = rnd.nextInt(3) == 0 ? special[rnd.nextInt(special.length)] : rnd.nextDouble();
                    sum += t[r * card + k];
                }
                for (int k = 0; k < card && sum > 0; k++) {
                    t[r * card + k] /= sum;
                }
            }
            Cpt c = new Cpt(1, new int[] {0}, new int[] {parentCard}, card, t);
            ObjectNode viaNodes = mapper.createObjectNode();
            ArrayNode rows = viaNodes.putArray("rows");
            for (int r = 0; r < c.rows(); r++) {
                ArrayNode row = rows.addArray();
                for (int k = 0; k < c.cardinality(); k++) {
                    row.add(c.p(r, k));
                }
            }
            ObjectNode viaText = mapper.createObjectNode();
            viaText.putRawValue("rows", new com.fasterxml.jackson.databind.util.RawValue(ModelJson.rowsText(c)));
            assertEquals(mapper.writeValueAsString(viaNodes), mapper.writeValueAsString(viaText), "trial " + trial);
        }
    }
}
